format: rcbf-gait-1
model:
  file: models/rabbit.yaml
  load_mass: 0
  rotor_inertia: false
  femur_length: 0.40000000000000002
  tibia_length: 0.40000000000000002
phase:
  theta_plus: -0.095944947955460311
  theta_minus: 0.40179845588183982
bezier:
  degree: 5
  coefficients:
    q31: [-0.034314383236357604, 0.18131814908530583, 0.073985762093996862, 0.21029379375494298, 0.086175756408112175, 0.035276702697565332]
    q32: [0.035276702697565332, -0.054300371207872247, -0.61497462305334394, -0.4742802631476643, -0.26378225310370396, -0.034314383236357604]
    q41: [0.15647129532667017, -0.097552165058405332, 3.2381818110625686e-17, 0.30498745766081586, 0.71919558780392467, 1.0127759311334243]
    q42: [1.0127759311334243, 1.3278106672630705, 1.8, 1.8, 0.93864676824488935, 0.15647129532667017]
properties:
  dtheta_plus: 0.71328960253471041
  step_length: 0.34999999999999987
  step_height: -0.14999999999999999
  step_duration: 0.61968613012735196
  speed: 0.56480205540193584
  max_abs_torque: 13.236830286006457
  min_normal_force_mg: 0.199341730053953
  max_friction_ratio: 0.22469321795367439
  swing_clearance_mid: 0.22634713866593512
  cost_of_transport: 0.26175159111222074
  torque_cost: 170.26549217339547
  zero_dynamics_eigenvalue: 0.26907696736921849
  impact_friction_ratio: 0.17668918494249988
  liftoff_velocity: 0.66880754102858375
provenance:
  command: rcbf gait library --clearance-floor 0.06 --descent-rate 0.1 --speed-min 0.3 --friction 0.5 --torso-max 0.6 --step-first 0.3 --step-spacing 0.05 --step-count 8 --max-seconds 60 --height-min -0.2 --height-max 0.2 --height-spacing 0.05 --out gaits/heights_grid/m0 (step 0.35 m, height -0.15 m, degree 5, started from rabbit_0.35_-0.10.yaml)
  rcbf_version: 0.1.0
  git: 5f7d850-dirty
  date: 2026-12-22T10:31:47Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 170.266
  max_constraint_violation: 1.50596e-06
  feasible: true
  evaluations: 850
  seconds: 0.198035
  nlopt_status: 3
  settings.step_length: 0.35
  settings.step_height: -0.15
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
  constraint.periodicity: 4.35213e-07
  constraint.eigenvalue: -0.630923
  constraint.phase_velocity: -5.73584
  constraint.torque_q31: -0.997697
  constraint.torque_q32: -0.99249
  constraint.torque_q41: -0.994672
  constraint.torque_q42: -0.992214
  constraint.normal_force: 1.50596e-06
  constraint.friction+: -0.072029
  constraint.friction-: -0.110983
  constraint.torso: -0.764688
  constraint.clearance: -1.27167e-09
  constraint.corner_previous_front: -0.167736
  constraint.corner_current_front: -3.14753
  constraint.clearance_mid: -3.52694
  constraint.swing_descent: -8.23452
  constraint.impact_friction+: -0.666367
  constraint.impact_friction-: -0.318379
  constraint.liftoff: -0.352963
  constraint.speed_min: -0.882673
