format: rcbf-gait-1
model:
  file: models/rabbit.yaml
  load_mass: 10
  load_position: 0.23999999999999999
  rotor_inertia: false
  femur_length: 0.40000000000000002
  tibia_length: 0.40000000000000002
phase:
  theta_plus: -0.13409912785353256
  theta_minus: 0.6952985917097062
bezier:
  degree: 5
  coefficients:
    q31: [-0.071665926642889316, 0.1552513408161327, 0.14045506445417721, 0.45530574037430455, 0.45505344203213888, 0.54611955735915796]
    q32: [0.54611955735915796, 0.46942757615334574, -0.24632246061876228, -0.41151090524530548, -0.40028673566678513, -0.071665926642889316]
    q41: [0.12647772810617966, -0.038712226178699821, 0, 0.03333492886667154, 0.36218709879445077, 0.54970219922856267]
    q42: [0.54970219922856267, 0.87259058882207985, 1.8, 1.8, 1.2935132635491784, 0.12647772810617966]
properties:
  dtheta_plus: 1.2567491781617375
  step_length: 0.6000000000000002
  step_height: -0.20000000000000001
  step_duration: 0.57309787555454383
  speed: 1.0469415881526785
  max_abs_torque: 39.857561254863214
  min_normal_force_mg: 0.19667411770957238
  max_friction_ratio: 0.3658203257265672
  swing_clearance_mid: 0.25227111772956656
  cost_of_transport: 0.21893313010048096
  torque_cost: 167.82927500801742
  zero_dynamics_eigenvalue: 0.29728430855498672
  impact_friction_ratio: 0.24152294622174872
  liftoff_velocity: 0.76671003150178041
provenance:
  command: rcbf gait library --clearance-floor 0.06 --descent-rate 0.1 --speed-min 0.3 --friction 0.5 --torso-max 0.6 --step-first 0.3 --step-spacing 0.05 --step-count 8 --max-seconds 60 --height-min -0.2 --height-max 0.2 --height-spacing 0.05 --out gaits/heights_grid/m10 (step 0.6 m, height -0.2 m, degree 5, started from rabbit_0.60_-0.15.yaml)
  rcbf_version: 0.1.0
  git: 5f7d850-dirty
  date: 2026-12-22T10:33:09Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 167.829
  max_constraint_violation: 8.76548e-06
  feasible: true
  evaluations: 562
  seconds: 0.135053
  nlopt_status: 3
  settings.step_length: 0.6
  settings.step_height: -0.2
  settings.stone_width: 0.05
  settings.corner_clearance: 0.02
  settings.speed: free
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
  constraint.periodicity: -8.76548e-06
  constraint.eigenvalue: -0.602716
  constraint.phase_velocity: -25.2559
  constraint.torque_q31: -0.995745
  constraint.torque_q32: -0.992467
  constraint.torque_q41: -0.988238
  constraint.torque_q42: -0.929394
  constraint.normal_force: 6.25056e-06
  constraint.friction+: -0.0407355
  constraint.friction-: -0.127962
  constraint.torso: -0.790547
  constraint.clearance: -3.46215e-07
  constraint.corner_previous_front: -0.0317229
  constraint.corner_current_front: -3.82159
  constraint.clearance_mid: -4.04542
  constraint.swing_descent: -4.87521
  constraint.impact_friction+: -0.720798
  constraint.impact_friction-: -0.251253
  constraint.liftoff: -0.268038
  constraint.speed_min: -2.48983
