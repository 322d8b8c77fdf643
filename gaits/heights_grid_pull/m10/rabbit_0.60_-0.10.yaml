format: rcbf-gait-1
model:
  file: models/rabbit.yaml
  load_mass: 10
  load_position: 0.23999999999999999
  rotor_inertia: false
  femur_length: 0.40000000000000002
  tibia_length: 0.40000000000000002
phase:
  theta_plus: -0.28633054328012447
  theta_minus: 0.51082663118967875
bezier:
  degree: 5
  coefficients:
    q31: [-0.11980897644787716, -0.07401014649716478, -0.14939204087521396, 0.59972727928706038, 0.27371579671491847, 0.38451460493392564]
    q32: [0.38451460493392564, 0.38171916691005786, -0.70773611495871935, -0.77349793238303477, -0.2231092767251189, -0.11980897644787716]
    q41: [0.007299239061913633, -0.017224095564110913, 0, 8.6725045903495801e-15, 0.55318287318390236, 0.59296642523791465]
    q42: [0.59296642523791465, 0.56929535093037809, 1.8, 1.799999999999998, 0, 0.007299239061913633]
properties:
  dtheta_plus: 0.97374040544392171
  step_length: 0.60000000000000009
  step_height: -0.10000000000000001
  step_duration: 1.4908296461356767
  speed: 0.40246046995056578
  max_abs_torque: 60.030386881207349
  min_normal_force_mg: 1.0083663009190369
  max_friction_ratio: 0.49939998809843761
  swing_clearance_mid: 0.14260752607526878
  cost_of_transport: 0.21173639728009994
  torque_cost: 1721.7601097321838
  zero_dynamics_eigenvalue: 0.50623015461659671
  impact_friction_ratio: 0.2721649592862026
  liftoff_velocity: 0.45967221508098499
provenance:
  command: rcbf gait library --clearance-floor 0.06 --descent-rate 0.1 --speed-min 0.3 --friction 0.5 --torso-max 0.6 --reach-r1 0.5 --touchdown-forward 0 --contact-pull-mass 200 --step-first 0.3 --step-spacing 0.05 --step-count 8 --max-seconds 60 --height-min -0.2 --height-max 0.2 --height-spacing 0.05 --out gaits/heights_grid_pull --loads 0,5,10,15,20 (load 10 kg) (step 0.6 m, height -0.1 m, degree 5, started from rabbit_0.60_-0.05.yaml)
  rcbf_version: 0.1.0
  git: 36f80cc-dirty
  date: 2026-12-22T13:41:28Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 1721.76
  max_constraint_violation: 6.29562e-06
  feasible: true
  evaluations: 563
  seconds: 0.131025
  nlopt_status: 3
  settings.step_length: 0.6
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
  constraint.periodicity: 1.82187e-07
  constraint.eigenvalue: -0.39377
  constraint.phase_velocity: -0.0260652
  constraint.torque_q31: -0.899692
  constraint.torque_q32: -0.974143
  constraint.torque_q41: -0.842039
  constraint.torque_q42: -0.977225
  constraint.normal_force: -0.808726
  constraint.friction+: -0.000745353
  constraint.friction-: -0.385711
  constraint.torso: -0.646581
  constraint.contact_pull: 6.29562e-06
  constraint.reach: -0.4
  constraint.clearance: -0.0269982
  constraint.corner_previous_front: -1.29792e-07
  constraint.corner_current_front: -2.52168
  constraint.clearance_mid: -1.85215
  constraint.swing_descent: -4.91729
  constraint.touchdown_forward: 1.95759e-08
  constraint.impact_friction+: -0.745063
  constraint.impact_friction-: -0.219838
  constraint.liftoff: -0.265265
  constraint.speed_min: -0.341531
