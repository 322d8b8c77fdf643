format: rcbf-gait-1
model:
  file: models/rabbit.yaml
  load_mass: 0
  rotor_inertia: false
  femur_length: 0.40000000000000002
  tibia_length: 0.40000000000000002
phase:
  theta_plus: -0.46597518092204382
  theta_minus: 0.3890939504974148
bezier:
  degree: 5
  coefficients:
    q31: [-1.6659751809220436, -2.9510501676447447, -0.65739942778596416, 0.3126701570859089, 0.59908176754741749, -0.24073658398614478]
    q32: [-0.24073658398614478, -1.3598177218166678, 1.4388238860372189, -1.4999994763051867, -1.499308797479574, -1.6659751809220436]
    q41: [1.2, 1.5934791631531229, 0.00074964244842641603, 0.017716863024186718, 0.016896310548033828, 0.059661068967119216]
    q42: [0.059661068967119216, 0.13518580161185256, 1.7998435438121994, 1.799648361590688, 1.2011383314410684, 1.2]
properties:
  dtheta_plus: 0.64552309868884727
  step_length: 0.59999999999999987
  step_height: 0.14999999999999999
  step_duration: 1.4599937507314502
  speed: 0.41096066315311458
  max_abs_torque: 99.739768206786977
  min_normal_force_mg: 0.59735775808538105
  max_friction_ratio: 0.44939644462053618
  swing_clearance_mid: 0.25030752207988649
  cost_of_transport: 0.96752069959046361
  torque_cost: 8016.0607569224358
  zero_dynamics_eigenvalue: 0.35216690023675773
  impact_friction_ratio: 0.44745950608577656
  liftoff_velocity: 0.098803898775421284
provenance:
  command: rcbf gait library --clearance-floor 0.06 --descent-rate 0.1 --step-first 0.3 --step-spacing 0.05 --step-count 8 --max-seconds 60 --height-min -0.2 --height-max 0.2 --height-spacing 0.05 --out gaits/heights (step 0.6 m, height 0.15 m, degree 5, started from rabbit_0.60_+0.10.yaml)
  rcbf_version: 0.1.0
  git: 90ac1b8-dirty
  date: 2026-12-22T07:15:57Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 8016.01
  max_constraint_violation: 6.57412e-06
  feasible: true
  evaluations: 909
  seconds: 0.141335
  nlopt_status: 3
  settings.step_length: 0.6
  settings.step_height: 0.15
  settings.stone_width: 0.05
  settings.corner_clearance: 0.02
  settings.speed: free
  settings.degree: 5
  settings.torque_limit: 150
  settings.min_normal_fraction: 0.2
  settings.friction: 0.6
  settings.clearance_mid: 0.05
  settings.clearance_floor: 0.06
  settings.max_eigenvalue: 0.9
  settings.samples: 26
  settings.steps: 100
  settings.final_steps: 400
  settings.final_samples: 201
  constraint.periodicity: -6.57412e-06
  constraint.eigenvalue: -0.547833
  constraint.phase_velocity: -0.363709
  constraint.torque_q31: -0.732834
  constraint.torque_q32: -0.820275
  constraint.torque_q41: -0.562328
  constraint.torque_q42: -0.975385
  constraint.normal_force: -0.397357
  constraint.friction+: -0.280623
  constraint.friction-: -0.197311
  constraint.clearance: -8.47044e-08
  constraint.corner_current_back: -3.63716
  constraint.corner_target_near: -2.69384
  constraint.clearance_mid: -4.00615
  constraint.swing_descent: -16.3373
  constraint.impact_friction+: -0.139237
  constraint.impact_friction-: -0.956108
  constraint.liftoff: -0.124746
