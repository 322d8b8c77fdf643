format: rcbf-gait-1
model:
  file: models/rabbit.yaml
  load_mass: 20
  load_position: 0.23999999999999999
  rotor_inertia: false
  femur_length: 0.40000000000000002
  tibia_length: 0.40000000000000002
phase:
  theta_plus: -0.15577523775535485
  theta_minus: 0.72892558751266123
bezier:
  degree: 5
  coefficients:
    q31: [-0.11063330322401298, 0.1142507043978304, 0.10613423355200838, 0.35807779733716238, 0.52438702780374802, 0.66938674466654691]
    q32: [0.66938674466654691, 0.54489513740604845, -0.22059451668056587, -0.59273395850722199, -0.5098557147529067, -0.11063330322401298]
    q41: [0.11011110870558045, -0.047791695596991798, 0, 2.8025309287215105e-16, 0.16548775862401663, 0.31947266346049291]
    q42: [0.31947266346049291, 0.73404200137235831, 1.7999999999999998, 1.8, 1.409478226963186, 0.11011110870558045]
properties:
  dtheta_plus: 1.3150467681712668
  step_length: 0.65000000000000013
  step_height: -0.20000000000000001
  step_duration: 0.58503358758630097
  speed: 1.1110473206875762
  max_abs_torque: 45.721691834353379
  min_normal_force_mg: 0.19697696123074782
  max_friction_ratio: 0.41595206744256141
  swing_clearance_mid: 0.25122157053149807
  cost_of_transport: 0.22762909693795139
  torque_cost: 165.24904361158974
  zero_dynamics_eigenvalue: 0.30436978720588781
  impact_friction_ratio: 0.24556085428175889
  liftoff_velocity: 0.77965167806408953
provenance:
  command: rcbf gait library --clearance-floor 0.06 --descent-rate 0.1 --speed-min 0.3 --friction 0.5 --torso-max 0.6 --reach-r1 0.5 --step-first 0.35 --step-spacing 0.05 --step-count 7 --max-seconds 60 --height-min -0.2 --height-max 0.2 --height-spacing 0.05 --out gaits/heights_grid/m20 --fallback gaits/heights_grid/m15 (step 0.65 m, height -0.2 m, degree 5, started from rabbit_0.65_-0.15.yaml)
  rcbf_version: 0.1.0
  git: 62c4aaf-dirty
  date: 2026-12-22T10:59:16Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 165.249
  max_constraint_violation: 7.40279e-06
  feasible: true
  evaluations: 563
  seconds: 0.0920897
  nlopt_status: 3
  settings.step_length: 0.65
  settings.step_height: -0.2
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
  constraint.periodicity: -5.53008e-06
  constraint.eigenvalue: -0.59563
  constraint.phase_velocity: -27.544
  constraint.torque_q31: -0.992665
  constraint.torque_q32: -0.995015
  constraint.torque_q41: -0.995379
  constraint.torque_q42: -0.90709
  constraint.normal_force: 7.40279e-06
  constraint.friction+: -0.0385917
  constraint.friction-: -0.142308
  constraint.torso: -0.833004
  constraint.reach: -0.4
  constraint.clearance: -2.23743e-07
  constraint.corner_previous_front: -0.0471614
  constraint.corner_current_front: -3.92748
  constraint.clearance_mid: -4.02443
  constraint.swing_descent: -4.20076
  constraint.impact_friction+: -0.72405
  constraint.impact_friction-: -0.247098
  constraint.liftoff: -0.264416
  constraint.speed_min: -2.70351
