format: rcbf-gait-1
model:
  file: models/rabbit.yaml
  load_mass: 15
  load_position: 0.23999999999999999
  rotor_inertia: false
  femur_length: 0.40000000000000002
  tibia_length: 0.40000000000000002
phase:
  theta_plus: -0.15483127225561763
  theta_minus: 0.72969924947592202
bezier:
  degree: 5
  coefficients:
    q31: [-0.11121413005443621, 0.11707221891838383, 0.14638158651312513, 0.37530132772408503, 0.53350997106387299, 0.67619492764845446]
    q32: [0.67619492764845446, 0.5653691897439922, -0.14419871413785051, -0.56991327448133933, -0.49306881932685309, -0.11121413005443621]
    q41: [0.11769231735134915, -0.037145136914044793, 6.8182737652402558e-17, 1.0320838381942533e-17, 0.16309534307298967, 0.31193524540864714]
    q42: [0.31193524540864714, 0.70856770997808993, 1.8, 1.8, 1.3850483825605577, 0.11769231735134915]
properties:
  dtheta_plus: 1.3390173868730793
  step_length: 0.65000000000000002
  step_height: -0.20000000000000001
  step_duration: 0.58099453653242261
  speed: 1.1187712777463037
  max_abs_torque: 43.880461567551208
  min_normal_force_mg: 0.19708559584662447
  max_friction_ratio: 0.41473041485307954
  swing_clearance_mid: 0.25313617434561042
  cost_of_transport: 0.21414782338491634
  torque_cost: 151.58300967926968
  zero_dynamics_eigenvalue: 0.30580886386847356
  impact_friction_ratio: 0.25555179477823486
  liftoff_velocity: 0.78391165305222321
provenance:
  command: rcbf gait library --clearance-floor 0.06 --descent-rate 0.1 --speed-min 0.3 --friction 0.5 --torso-max 0.6 --reach-r1 0.5 --step-first 0.35 --step-spacing 0.05 --step-count 7 --max-seconds 60 --height-min -0.2 --height-max 0.2 --height-spacing 0.05 --out gaits/heights_grid/m15 --fallback gaits/heights_grid/m10 (step 0.65 m, height -0.2 m, degree 5, started from rabbit_0.65_-0.15.yaml)
  rcbf_version: 0.1.0
  git: 62c4aaf-dirty
  date: 2026-12-22T10:58:37Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 151.583
  max_constraint_violation: 7.27588e-06
  feasible: true
  evaluations: 564
  seconds: 0.0894696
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
  constraint.periodicity: -5.50527e-06
  constraint.eigenvalue: -0.594191
  constraint.phase_velocity: -28.885
  constraint.torque_q31: -0.995347
  constraint.torque_q32: -0.996259
  constraint.torque_q41: -0.996401
  constraint.torque_q42: -0.914422
  constraint.normal_force: 7.27588e-06
  constraint.friction+: -0.037201
  constraint.friction-: -0.145044
  constraint.torso: -0.829228
  constraint.reach: -0.4
  constraint.clearance: -2.47102e-07
  constraint.corner_previous_front: -0.0574532
  constraint.corner_current_front: -3.87838
  constraint.clearance_mid: -4.06272
  constraint.swing_descent: -4.29027
  constraint.impact_friction+: -0.732027
  constraint.impact_friction-: -0.236837
  constraint.liftoff: -0.266413
  constraint.speed_min: -2.72925
