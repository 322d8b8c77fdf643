format: rcbf-gait-1
model:
  file: models/rabbit.yaml
  load_mass: 0
  rotor_inertia: false
  femur_length: 0.40000000000000002
  tibia_length: 0.40000000000000002
phase:
  theta_plus: -0.56106520207470667
  theta_minus: 0.31660152841106376
bezier:
  degree: 5
  coefficients:
    q31: [-1.7610652020583875, -4.084753584785263, 0.29083990340301846, -1.1275947015903898, 1.4999999999764118, -0.33952750375382679]
    q32: [-0.33952750375382679, -2.6132300620988218, 1.4999999999996072, -1.4999999999986469, -1.4999999999888258, -1.7610652020583875]
    q41: [1.2, 1.4891280410515735, 0, 0.14525290976366034, 0, 0.11225806436241884]
    q42: [0.11225806436241884, 0.26379381004385405, 1.8, 1.8, 0.40929325145017748, 1.2]
properties:
  dtheta_plus: 0.36021653457917968
  step_length: 0.60000000000000009
  step_height: 0.20000000000000001
  step_duration: 710910.66849369486
  speed: 8.4398789692002148e-07
  max_abs_torque: 98.571955349454214
  min_normal_force_mg: 0.41090580377285335
  max_friction_ratio: 0.96515858796640064
  swing_clearance_mid: 0.18525729452872336
  cost_of_transport: 1.5605807968427916
  torque_cost: 6210957876.4100189
  zero_dynamics_eigenvalue: 0.33182178241068711
  impact_friction_ratio: 0.6000000055978002
  liftoff_velocity: 0.099699635735458161
provenance:
  command: rcbf gait library --clearance-floor 0.06 --descent-rate 0.1 --step-first 0.3 --step-spacing 0.05 --step-count 8 --max-seconds 60 --height-min -0.2 --height-max 0.2 --height-spacing 0.05 --out gaits/heights (step 0.6 m, height 0.2 m, degree 5, started from rabbit_0.60_+0.15.yaml)
  rcbf_version: 0.1.0
  git: 90ac1b8-dirty
  date: 2026-12-22T07:15:58Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 5.2049e+09
  max_constraint_violation: 84.1688
  feasible: false
  evaluations: 789
  seconds: 0.137118
  nlopt_status: 3
  settings.step_length: 0.6
  settings.step_height: 0.2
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
  constraint.periodicity: -0.29915
  constraint.eigenvalue: -0.568178
  constraint.phase_velocity: 84.1688
  constraint.torque_q31: -0.420563
  constraint.torque_q32: -0.815914
  constraint.torque_q41: -0.783359
  constraint.torque_q42: -0.969441
  constraint.normal_force: -0.211325
  constraint.friction+: -0.33008
  constraint.friction-: 0.15801
  constraint.clearance: 0.100905
  constraint.corner_current_back: -2.66393
  constraint.corner_target_near: -2.45706
  constraint.clearance_mid: -2.70515
  constraint.swing_descent: -34.9037
  constraint.impact_friction+: 4.80007e-09
  constraint.impact_friction-: -1.02899
  constraint.liftoff: -0.237671
