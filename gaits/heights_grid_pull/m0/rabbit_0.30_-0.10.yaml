format: rcbf-gait-1
model:
  file: models/rabbit.yaml
  load_mass: 0
  rotor_inertia: false
  femur_length: 0.40000000000000002
  tibia_length: 0.40000000000000002
phase:
  theta_plus: -0.19364890255538397
  theta_minus: 0.21367248903284553
bezier:
  degree: 5
  coefficients:
    q31: [-0.29621800631118, -0.18228062020701724, -0.2249275778209065, 0.35661622275225785, -0.27573197699262869, -0.28149385138017358]
    q32: [-0.28149385138017358, -0.29480535327245805, -0.71330237447034017, -0.69769985675696689, -0.57598738421437257, -0.29621800631118]
    q41: [0.25330163663954697, 0.084444402179444961, 3.9747444566381671e-17, 0.29355059212329726, 0.88094152510962631, 1.0384961099539931]
    q42: [1.0384961099539931, 1.1074225084037128, 1.2898149264107008, 1.8, 0.69376344869371298, 0.25330163663954697]
properties:
  dtheta_plus: 0.60426478533215133
  step_length: 0.3000000000000001
  step_height: -0.10000000000000001
  step_duration: 0.99998757981383557
  speed: 0.30000372610212833
  max_abs_torque: 52.672690316639674
  min_normal_force_mg: 0.80117230707862452
  max_friction_ratio: 0.4503077159169418
  swing_clearance_mid: 0.15243419705306838
  cost_of_transport: 0.47480400589174665
  torque_cost: 2410.4998538658569
  zero_dynamics_eigenvalue: 0.53525917233352271
  impact_friction_ratio: 0.078039929614866485
  liftoff_velocity: 0.33342327118009718
provenance:
  command: rcbf gait library --clearance-floor 0.06 --descent-rate 0.1 --speed-min 0.3 --friction 0.5 --torso-max 0.6 --reach-r1 0.5 --touchdown-forward 0 --contact-pull-mass 200 --step-first 0.3 --step-spacing 0.05 --step-count 8 --max-seconds 60 --height-min -0.2 --height-max 0.2 --height-spacing 0.05 --out gaits/heights_grid_pull --loads 0,5,10,15,20 (load 0 kg) (step 0.3 m, height -0.1 m, degree 5, started from rabbit_0.30_-0.05.yaml)
  rcbf_version: 0.1.0
  git: 36f80cc-dirty
  date: 2026-12-22T13:43:19Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 2410.5
  max_constraint_violation: 3.10068e-06
  feasible: true
  evaluations: 969
  seconds: 0.238856
  nlopt_status: 3
  settings.step_length: 0.3
  settings.step_height: -0.1
  settings.stone_width: 0.05
  settings.corner_clearance: 0.02
  settings.speed: free
  settings.reach_R1: 0.5
  settings.speed_min: 0.3
  settings.contact_pull_mass: 200
  settings.degree: 5
  settings.torque_limit: 150
  settings.min_normal_fraction: 0.2
  settings.friction: 0.5
  settings.clearance_mid: 0.05
  settings.clearance_floor: 0.06
  settings.max_eigenvalue: 0.9
  settings.samples: 26
  settings.steps: 100
  settings.final_steps: 400
  settings.final_samples: 201
  constraint.periodicity: 2.31011e-06
  constraint.eigenvalue: -0.364741
  constraint.phase_velocity: -0.943694
  constraint.torque_q31: -0.876903
  constraint.torque_q32: -0.974036
  constraint.torque_q41: -0.877184
  constraint.torque_q42: -0.996162
  constraint.normal_force: -0.601224
  constraint.friction+: -0.0452234
  constraint.friction-: -0.384467
  constraint.torso: -0.783277
  constraint.contact_pull: 3.00635e-06
  constraint.reach: -0.4
  constraint.clearance: -1.224e-07
  constraint.corner_previous_front: -5.47876e-08
  constraint.corner_current_front: -2.65452
  constraint.clearance_mid: -2.04868
  constraint.swing_descent: -8.17966
  constraint.touchdown_forward: 3.10068e-06
  constraint.impact_friction+: -0.576288
  constraint.impact_friction-: -0.420681
  constraint.liftoff: -0.299255
  constraint.speed_min: -1.15636e-06
