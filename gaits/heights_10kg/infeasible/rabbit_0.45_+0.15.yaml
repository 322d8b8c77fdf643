format: rcbf-gait-1
model:
  file: models/rabbit.yaml
  load_mass: 10
  load_position: 0.23999999999999999
  rotor_inertia: false
  femur_length: 0.40000000000000002
  tibia_length: 0.40000000000000002
phase:
  theta_plus: -0.39252650650756216
  theta_minus: 0.25414363524829564
bezier:
  degree: 5
  coefficients:
    q31: [-1.1542007249202269, -2.2856395824286735, -0.34548108735406469, -0.66785383429827583, 0.74481736506182172, -0.099685209408890474]
    q32: [-0.099685209408890474, -1.30707383695826, 1.4999999997450446, -1.5, -1.5, -1.1542007249202269]
    q41: [1.1999999998875068, 1.5221957631526855, 4.8367269391003109e-12, 1.6598525151789818, 9.1282745251497488e-12, 0.38430925237654956]
    q42: [0.38430925237654956, 0.8811395122064436, 1.7999999999949134, 6.4873768509943197e-10, 1.7999999999990473, 1.1999999998875068]
properties:
  dtheta_plus: 0.28604205841236835
  step_length: 0.44999999999999996
  step_height: 0.14999999999999999
  step_duration: 513025.67826677451
  speed: 8.7714907667058124e-07
  max_abs_torque: 127.36076326781497
  min_normal_force_mg: 0.92416381142377957
  max_friction_ratio: 0.66433436488742015
  swing_clearance_mid: 0.047212620411349826
  cost_of_transport: 1.3736852537586526
  torque_cost: 9284374616.2719574
  zero_dynamics_eigenvalue: 0.46535540701515743
  impact_friction_ratio: 0.40688066688489299
  liftoff_velocity: 0.066222621781878863
provenance:
  command: rcbf gait library --clearance-floor 0.06 --descent-rate 0.1 --friction 0.5 --torso-max 0.6 --step-first 0.3 --step-spacing 0.05 --step-count 8 --max-seconds 60 --height-min -0.2 --height-max 0.2 --height-spacing 0.05 --out /tmp/heights_t6 (step 0.45 m, height 0.15 m, degree 5, started from rabbit_0.45_+0.10.yaml)
  rcbf_version: 0.1.0
  git: e2a947f-dirty
  date: 2026-12-22T08:27:49Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 1.10983e+09
  max_constraint_violation: 4.01528
  feasible: false
  evaluations: 2117
  seconds: 0.779395
  nlopt_status: 3
  settings.step_length: 0.45
  settings.step_height: 0.15
  settings.stone_width: 0.05
  settings.corner_clearance: 0.02
  settings.speed: free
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
  constraint.periodicity: -0.239691
  constraint.eigenvalue: -0.434645
  constraint.phase_velocity: 4.01528
  constraint.torque_q31: -0.455135
  constraint.torque_q32: -0.683618
  constraint.torque_q41: -0.523998
  constraint.torque_q42: -0.961544
  constraint.normal_force: -0.64385
  constraint.friction+: -0.304948
  constraint.friction-: 0.0438428
  constraint.torso: 0.000867156
  constraint.clearance: 0.52774
  constraint.corner_current_back: -0.527649
  constraint.corner_target_near: -0.531853
  constraint.clearance_mid: 0.0557476
  constraint.swing_descent: -29.0116
  constraint.impact_friction+: -0.086253
  constraint.impact_friction-: -0.84001
  constraint.liftoff: -0.171521
