format: rcbf-gait-1
model:
  file: models/rabbit.yaml
  load_mass: 5
  load_position: 0.23999999999999999
  rotor_inertia: false
  femur_length: 0.40000000000000002
  tibia_length: 0.40000000000000002
phase:
  theta_plus: -0.24522283870719833
  theta_minus: 0.33877554065623267
bezier:
  degree: 5
  coefficients:
    q31: [-0.21030637203204028, -0.11157933186942991, -0.11923564566527224, 0.27308512791999945, 0.015795334054240429, 0.11299690505991389]
    q32: [0.11299690505991389, 0.1710887538587666, -0.4961743454292617, -0.69438908625789786, -0.35487739136206403, -0.21030637203204028]
    q41: [0.030584692279485862, 0.068158007054150815, 0, 0, 0.44794494349024583, 0.5519748968224395]
    q42: [0.5519748968224395, 0.62879226367847207, 1.4377338312904817, 0.92928231356322133, 2.9167794949768231e-14, 0.030584692279485862]
properties:
  dtheta_plus: 0.92881348220066529
  step_length: 0.45000000000000007
  step_height: -0.050000000000000003
  step_duration: 1.2635584825832875
  speed: 0.35613705752660979
  max_abs_torque: 39.127855955122683
  min_normal_force_mg: 0.89291561171125888
  max_friction_ratio: 0.45500356937628644
  swing_clearance_mid: 0.070361321905831109
  cost_of_transport: 0.1540309311328506
  torque_cost: 867.97281346265402
  zero_dynamics_eigenvalue: 0.57353862385133991
  impact_friction_ratio: 0.19797520472333324
  liftoff_velocity: 0.43624726129347308
provenance:
  command: rcbf gait library --clearance-floor 0.06 --descent-rate 0.1 --speed-min 0.3 --friction 0.5 --torso-max 0.6 --reach-r1 0.5 --touchdown-forward 0 --contact-pull-mass 200 --step-first 0.3 --step-spacing 0.05 --step-count 8 --max-seconds 60 --height-min -0.2 --height-max 0.2 --height-spacing 0.05 --out gaits/heights_grid_pull --loads 0,5,10,15,20 (load 5 kg) (step 0.45 m, height -0.05 m, degree 5, started from rabbit_0.45.yaml)
  rcbf_version: 0.1.0
  git: 36f80cc-dirty
  date: 2026-12-22T13:41:59Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 867.973
  max_constraint_violation: 2.88181e-06
  feasible: true
  evaluations: 750
  seconds: 0.190785
  nlopt_status: 3
  settings.step_length: 0.45
  settings.step_height: -0.05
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
  constraint.periodicity: 3.22557e-07
  constraint.eigenvalue: -0.326461
  constraint.phase_velocity: -0.111736
  constraint.torque_q31: -0.931956
  constraint.torque_q32: -0.972471
  constraint.torque_q41: -0.942437
  constraint.torque_q42: -0.992278
  constraint.normal_force: -0.692916
  constraint.friction+: -0.0469132
  constraint.friction-: -0.342935
  constraint.torso: -0.909149
  constraint.contact_pull: 8.92274e-08
  constraint.reach: -0.35898
  constraint.clearance: 2.88181e-06
  constraint.corner_previous_front: -0.0604901
  constraint.corner_current_front: -1.05652
  constraint.clearance_mid: -0.407226
  constraint.swing_descent: -4.57712
  constraint.touchdown_forward: -1.53386
  constraint.impact_friction+: -0.684686
  constraint.impact_friction-: -0.296274
  constraint.liftoff: -0.311445
  constraint.speed_min: -0.18712
