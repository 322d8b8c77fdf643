format: rcbf-gait-1
model:
  file: models/rabbit.yaml
  load_mass: 5
  load_position: 0.23999999999999999
  rotor_inertia: false
  femur_length: 0.40000000000000002
  tibia_length: 0.40000000000000002
phase:
  theta_plus: -0.42071246248790939
  theta_minus: 0.29040390646824604
bezier:
  degree: 5
  coefficients:
    q31: [-1.3118563877039437, -2.0170215630448727, -0.75144438021878612, 0.13477933208935766, 0.32825388496067126, -0.14964256731753911]
    q32: [-0.14964256731753911, -0.84632311601797527, 1.4999999999996647, -1.3519376318710923, -1.4999999999995086, -1.3118563877039437]
    q41: [1.1644703133349301, 1.50329128744862, 2.0567601890592121e-11, 1.2989730785510507, 0.00058559694095965706, 0.26227541047443192]
    q42: [0.26227541047443192, 0.60382861080285721, 1.7999999999956395, 1.7999999999953484, 1.7999999999988709, 1.1644703133349301]
properties:
  dtheta_plus: 0.50959397053264499
  step_length: 0.50000000000000011
  step_height: 0.14999999999999999
  step_duration: 472893.13227315655
  speed: 1.0573213393828394e-06
  max_abs_torque: 111.94559584081614
  min_normal_force_mg: 0.69618073262819957
  max_friction_ratio: 0.42602849166029
  swing_clearance_mid: 0.24937092714655384
  cost_of_transport: 0.86874448717476371
  torque_cost: 3465929569.1559358
  zero_dynamics_eigenvalue: 0.40475327501501812
  impact_friction_ratio: 0.15687561963089536
  liftoff_velocity: 0.080398204276235785
provenance:
  command: rcbf gait library --clearance-floor 0.06 --descent-rate 0.1 --speed-min 0.3 --friction 0.5 --torso-max 0.6 --reach-r1 0.5 --step-first 0.3 --step-spacing 0.05 --step-count 8 --max-seconds 60 --height-min -0.2 --height-max 0.2 --height-spacing 0.05 --out gaits/heights_grid --loads 0,5,10,15,20 (load 5 kg) (step 0.5 m, height 0.15 m, degree 5, started from rabbit_0.50_+0.10.yaml)
  rcbf_version: 0.1.0
  git: 1323ce1-dirty
  date: 2026-12-22T11:14:22Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 13574.8
  max_constraint_violation: 0.224014
  feasible: false
  evaluations: 2980
  seconds: 0.527015
  nlopt_status: 3
  settings.step_length: 0.5
  settings.step_height: 0.15
  settings.stone_width: 0.05
  settings.corner_clearance: 0.02
  settings.speed: free
  settings.reach_R1: 0.5
  settings.speed_min: 0.3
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
  constraint.periodicity: -0.224014
  constraint.eigenvalue: -0.495247
  constraint.phase_velocity: -0.789635
  constraint.torque_q31: -0.462845
  constraint.torque_q32: -0.611847
  constraint.torque_q41: -0.0976422
  constraint.torque_q42: -0.946895
  constraint.normal_force: -0.425036
  constraint.friction+: -0.0768401
  constraint.friction-: 0.00902042
  constraint.torso: -0.012254
  constraint.reach: -0.19345
  constraint.clearance: 0.0337243
  constraint.corner_current_back: -4.03821
  constraint.corner_target_near: -2.34376
  constraint.clearance_mid: -3.98742
  constraint.swing_descent: -18.0659
  constraint.impact_friction+: -0.338979
  constraint.impact_friction-: -0.648939
  constraint.liftoff: -0.122011
  constraint.speed_min: -0.224761
