format: rcbf-gait-1
model:
  file: models/rabbit.yaml
  load_mass: 20
  load_position: 0.23999999999999999
  rotor_inertia: false
  femur_length: 0.40000000000000002
  tibia_length: 0.40000000000000002
phase:
  theta_plus: -0.25853105517030284
  theta_minus: 0.44748410759448426
bezier:
  degree: 5
  coefficients:
    q31: [-0.33049303727299356, -0.10169808342701625, 0.025876992142032689, 0.04548724464342304, 0.21142517839779898, 0.43289491807160108]
    q32: [0.43289491807160108, 0.4546302319625361, -0.052403512064971944, -0.93100812968160174, -0.79409025775113584, -0.33049303727299356]
    q41: [0.15530785123576935, -0.0095457859798122047, 0, 0, 0, 0.040562266076154159]
    q42: [0.040562266076154159, 0.22941862949590555, 1.7999999999999996, 1.8, 1.2389306084938676, 0.15530785123576935]
properties:
  dtheta_plus: 1.1289532012794241
  step_length: 0.54999999999999993
  step_height: -0.050000000000000003
  step_duration: 0.85583669818629404
  speed: 0.64264596407886077
  max_abs_torque: 23.774360743223259
  min_normal_force_mg: 0.74177867908213035
  max_friction_ratio: 0.50001015689323092
  swing_clearance_mid: 0.21719187759036518
  cost_of_transport: 0.16167868372322877
  torque_cost: 136.89480369942004
  zero_dynamics_eigenvalue: 0.48798012268443997
  impact_friction_ratio: 0.3566847999486763
  liftoff_velocity: 0.58792906112639276
provenance:
  command: rcbf gait library --clearance-floor 0.06 --descent-rate 0.1 --speed-min 0.3 --friction 0.5 --torso-max 0.6 --reach-r1 0.5 --step-first 0.3 --step-spacing 0.05 --step-count 8 --max-seconds 60 --height-min -0.2 --height-max 0.2 --height-spacing 0.05 --out gaits/heights_grid --loads 0,5,10,15,20 (load 20 kg) (step 0.55 m, height -0.05 m, degree 5, started from rabbit_0.55.yaml)
  rcbf_version: 0.1.0
  git: 1323ce1-dirty
  date: 2026-12-22T11:15:27Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 136.895
  max_constraint_violation: 7.49091e-06
  feasible: true
  evaluations: 801
  seconds: 0.128386
  nlopt_status: 3
  settings.step_length: 0.55
  settings.step_height: -0.05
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
  constraint.periodicity: 5.64949e-07
  constraint.eigenvalue: -0.41202
  constraint.phase_velocity: -6.19786
  constraint.torque_q31: -0.992522
  constraint.torque_q32: -0.994981
  constraint.torque_q41: -0.999072
  constraint.torque_q42: -0.974879
  constraint.normal_force: -0.541779
  constraint.friction+: 7.49091e-06
  constraint.friction-: -0.38117
  constraint.torso: -0.884302
  constraint.reach: -0.4
  constraint.clearance: 1.17168e-06
  constraint.corner_previous_front: -0.824653
  constraint.corner_current_front: -3.18353
  constraint.clearance_mid: -3.34384
  constraint.swing_descent: -2.20257
  constraint.impact_friction+: -0.806893
  constraint.impact_friction-: -0.134986
  constraint.liftoff: -0.295083
  constraint.speed_min: -1.14215
