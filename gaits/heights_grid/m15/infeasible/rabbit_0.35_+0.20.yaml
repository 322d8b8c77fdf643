format: rcbf-gait-1
model:
  file: models/rabbit.yaml
  load_mass: 15
  load_position: 0.23999999999999999
  rotor_inertia: false
  femur_length: 0.40000000000000002
  tibia_length: 0.40000000000000002
phase:
  theta_plus: -0.46046865572533136
  theta_minus: 0.071385893399527361
bezier:
  degree: 5
  coefficients:
    q31: [-1.2559376922165373, -1.7492863166747914, 0.0091856341070374065, -0.099567456141727226, 0.20581707238278604, -0.25146206249940722]
    q32: [-0.25146206249940722, -0.80134539348695233, 1.4999999999970126, -0.73321288558229847, -1.5, -1.2559376922165373]
    q41: [1.2000012, 1.375315285903348, 0, 0, 0, 0.25475903881545697]
    q42: [0.25475903881545697, 0.53287763013795386, 1.7999999999985168, 1.799999999999006, 1.7999999999999661, 1.2000012]
properties:
  dtheta_plus: 0
  step_length: 0.34999999999999987
  step_height: 0.20000000000000001
  step_duration: 531854.54912485997
  speed: 6.5807465702024607e-07
  max_abs_torque: 76.690453420616294
  min_normal_force_mg: 0.41767604512090378
  max_friction_ratio: 0.34994486294431093
  swing_clearance_mid: 0.30058424228875047
  cost_of_transport: 1.0426674551507407
  torque_cost: 3189418932.8694167
  zero_dynamics_eigenvalue: 0.50649362079862026
  impact_friction_ratio: 0.17809544691646848
  liftoff_velocity: 0
provenance:
  command: rcbf gait library --clearance-floor 0.06 --descent-rate 0.1 --speed-min 0.3 --friction 0.5 --torso-max 0.6 --reach-r1 0.5 --step-first 0.35 --step-spacing 0.05 --step-count 7 --max-seconds 60 --height-min -0.2 --height-max 0.2 --height-spacing 0.05 --out gaits/heights_grid/m15 --fallback gaits/heights_grid/m10 (step 0.35 m, height 0.2 m, degree 5, started from rabbit_0.35_+0.10.yaml)
  rcbf_version: 0.1.0
  git: 62c4aaf-dirty
  date: 2026-12-22T10:58:24Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 2.16944e+09
  max_constraint_violation: 50.0489
  feasible: false
  evaluations: 376
  seconds: 0.101054
  nlopt_status: "stopped: nlopt roundoff-limited"
  settings.step_length: 0.35
  settings.step_height: 0.2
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
  constraint.periodicity: -1.69066
  constraint.eigenvalue: -0.393506
  constraint.phase_velocity: 50.0489
  constraint.torque_q31: -0.875223
  constraint.torque_q32: -0.926326
  constraint.torque_q41: -0.358223
  constraint.torque_q42: -0.987552
  constraint.normal_force: -0.21856
  constraint.friction+: -0.201313
  constraint.friction-: -0.120791
  constraint.torso: -0.447081
  constraint.reach: -0.330881
  constraint.clearance: 0.281581
  constraint.corner_current_back: -4.76226
  constraint.corner_target_near: -1.02732
  constraint.clearance_mid: -5.01168
  constraint.swing_descent: -22.6834
  constraint.impact_friction+: -0.316918
  constraint.impact_friction-: -0.667591
  constraint.liftoff: -0.132915
  constraint.speed_min: 0.999998
