format: rcbf-gait-1
model:
  file: models/rabbit.yaml
  load_mass: 0
  rotor_inertia: false
  femur_length: 0.40000000000000002
  tibia_length: 0.40000000000000002
phase:
  theta_plus: -0.0952586930419526
  theta_minus: 0.49976623620069494
bezier:
  degree: 5
  coefficients:
    q31: [0.0040313891264305568, 0.21762223822104562, 0.15142106485631662, 0.35255611956858185, 0.16588356104850466, 0.11771016656342204]
    q32: [0.11771016656342204, 0.004630031851668881, -0.49728307572468688, -0.257591457146086, -0.22742680680540553, 0.0040313891264305568]
    q41: [0.16371902962685012, -0.15850057528045117, 0, 0.38311065900404195, 0.84316991984865308, 1.1264113332381622]
    q42: [1.1264113332381622, 1.4209812527877399, 1.8, 1.8, 1.0843483086780175, 0.16371902962685012]
properties:
  dtheta_plus: 0.67305553093429249
  step_length: 0.39999999999999997
  step_height: -0.20000000000000001
  step_duration: 0.68513833910013722
  speed: 0.58382369978793069
  max_abs_torque: 28.665617099855375
  min_normal_force_mg: 0.19988867975739366
  max_friction_ratio: 0.24334662552838021
  swing_clearance_mid: 0.24339772895298287
  cost_of_transport: 0.32043974918419094
  torque_cost: 264.77960714157729
  zero_dynamics_eigenvalue: 0.21724735275468943
  impact_friction_ratio: 0.1835142289180523
  liftoff_velocity: 0.60732472602814558
provenance:
  command: rcbf gait library --clearance-floor 0.06 --descent-rate 0.1 --speed-min 0.3 --friction 0.5 --torso-max 0.6 --step-first 0.3 --step-spacing 0.05 --step-count 8 --max-seconds 60 --height-min -0.2 --height-max 0.2 --height-spacing 0.05 --out gaits/heights_grid/m0 (step 0.4 m, height -0.2 m, degree 5, started from rabbit_0.40_-0.15.yaml)
  rcbf_version: 0.1.0
  git: 5f7d850-dirty
  date: 2026-12-22T10:31:50Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 264.78
  max_constraint_violation: 3.10362e-06
  feasible: true
  evaluations: 750
  seconds: 0.197206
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
  constraint.periodicity: 7.51962e-07
  constraint.eigenvalue: -0.682753
  constraint.phase_velocity: -6.06477
  constraint.torque_q31: -0.994827
  constraint.torque_q32: -0.995006
  constraint.torque_q41: -0.989508
  constraint.torque_q42: -0.963479
  constraint.normal_force: 3.10362e-06
  constraint.friction+: -0.0934941
  constraint.friction-: -0.0937129
  constraint.torso: -0.66152
  constraint.clearance: 2.8845e-07
  constraint.corner_previous_front: -0.127321
  constraint.corner_current_front: -3.37523
  constraint.clearance_mid: -3.86795
  constraint.swing_descent: -7.9261
  constraint.impact_friction+: -0.672287
  constraint.impact_friction-: -0.311287
  constraint.liftoff: -0.269231
  constraint.speed_min: -0.946078
