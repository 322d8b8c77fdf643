format: rcbf-gait-1
model:
  file: models/rabbit.yaml
  load_mass: 20
  load_position: 0.23999999999999999
  rotor_inertia: false
  femur_length: 0.40000000000000002
  tibia_length: 0.40000000000000002
phase:
  theta_plus: -0.091341180967046132
  theta_minus: 0.50232141542520159
bezier:
  degree: 5
  coefficients:
    q31: [-0.021173050281191499, 0.16533006131497857, -0.075255862925425424, 0.33893276413132373, 0.13007003334429612, 0.069939132931066753]
    q32: [0.069939132931066753, -0.11035410895648824, -0.8855279145991809, -0.30099499113439954, -0.27898622202507156, -0.021173050281191499]
    q41: [0.10708738373618566, -0.17776134742530941, 4.9266629956655175e-17, 0.26965967624124371, 0.79499207238503733, 1.1121882100961646]
    q42: [1.1121882100961646, 1.5245226759506183, 1.7999999999999998, 1.8, 1.1084204373398783, 0.10708738373618566]
properties:
  dtheta_plus: 0.60551783285998761
  step_length: 0.39999999999999991
  step_height: -0.20000000000000001
  step_duration: 0.70469871492237435
  speed: 0.56761846095329072
  max_abs_torque: 32.352945763246353
  min_normal_force_mg: 0.19979268944685225
  max_friction_ratio: 0.28452195867535923
  swing_clearance_mid: 0.24307601825907349
  cost_of_transport: 0.39226354251649592
  torque_cost: 354.93254316441187
  zero_dynamics_eigenvalue: 0.21850281823283713
  impact_friction_ratio: 0.14345325844119844
  liftoff_velocity: 0.63196728593870199
provenance:
  command: rcbf gait library --clearance-floor 0.06 --descent-rate 0.1 --speed-min 0.3 --friction 0.5 --torso-max 0.6 --step-first 0.35 --step-spacing 0.05 --step-count 7 --max-seconds 60 --height-min -0.2 --height-max 0.2 --height-spacing 0.05 --out gaits/heights_grid/m20 (step 0.4 m, height -0.2 m, degree 5, started from rabbit_0.40_-0.15.yaml)
  rcbf_version: 0.1.0
  git: 5f7d850-dirty
  date: 2026-12-22T10:33:45Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 354.932
  max_constraint_violation: 7.60016e-06
  feasible: true
  evaluations: 901
  seconds: 0.154797
  nlopt_status: 3
  settings.step_length: 0.4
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
  constraint.periodicity: -2.73036e-06
  constraint.eigenvalue: -0.681497
  constraint.phase_velocity: -4.3888
  constraint.torque_q31: -0.991458
  constraint.torque_q32: -0.989864
  constraint.torque_q41: -0.986769
  constraint.torque_q42: -0.953479
  constraint.normal_force: 7.60016e-06
  constraint.friction+: -0.107639
  constraint.friction-: -0.0430942
  constraint.torso: -0.775537
  constraint.clearance: -1.189e-06
  constraint.corner_previous_front: -0.107072
  constraint.corner_current_front: -3.77059
  constraint.clearance_mid: -3.86152
  constraint.swing_descent: -7.64721
  constraint.impact_friction+: -0.636933
  constraint.impact_friction-: -0.352934
  constraint.liftoff: -0.286164
  constraint.speed_min: -0.892065
