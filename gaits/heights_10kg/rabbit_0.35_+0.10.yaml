format: rcbf-gait-1
model:
  file: models/rabbit.yaml
  load_mass: 10
  load_position: 0.23999999999999999
  rotor_inertia: false
  femur_length: 0.40000000000000002
  tibia_length: 0.40000000000000002
phase:
  theta_plus: -0.28153239373414352
  theta_minus: 0.1927510791312208
bezier:
  degree: 5
  coefficients:
    q31: [-0.98283549564463524, -1.747833905494494, -0.47096076867445552, -0.038842097413359165, 0.52854286721297472, -0.11649230510503429]
    q32: [-0.11649230510503429, -1.0297949893102465, 1.2987695123509899, -1.5, -1.4999987876419079, -0.98283549564463524]
    q41: [0.95656735136167703, 0.92596265524056742, 5.8118810014164189e-22, 5.2962399007836119e-17, 0, 0.17244791601320369]
    q42: [0.17244791601320369, 0.39319203810865766, 1.8, 1.8, 1.8, 0.95656735136167703]
properties:
  dtheta_plus: 0.28458594081635363
  step_length: 0.35000000000000009
  step_height: 0.10000000000000001
  step_duration: 1.4306325277729213
  speed: 0.24464703074020572
  max_abs_torque: 74.744941461669995
  min_normal_force_mg: 1.1368354253972401
  max_friction_ratio: 0.24326766977855785
  swing_clearance_mid: 0.28547413557560691
  cost_of_transport: 0.87957406412078265
  torque_cost: 7949.0890661837266
  zero_dynamics_eigenvalue: 0.62664567750265088
  impact_friction_ratio: 0.42394203885614345
  liftoff_velocity: 0.12786848152183306
provenance:
  command: rcbf gait library --clearance-floor 0.06 --descent-rate 0.1 --friction 0.5 --torso-max 0.6 --step-first 0.3 --step-spacing 0.05 --step-count 8 --max-seconds 60 --height-min -0.2 --height-max 0.2 --height-spacing 0.05 --out /tmp/heights_t6 (step 0.35 m, height 0.1 m, degree 5, started from rabbit_0.35_+0.05.yaml)
  rcbf_version: 0.1.0
  git: e2a947f-dirty
  date: 2026-12-22T08:27:41Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 7949.09
  max_constraint_violation: 2.52846e-06
  feasible: true
  evaluations: 4647
  seconds: 1.40148
  nlopt_status: 3
  settings.step_length: 0.35
  settings.step_height: 0.1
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
  constraint.periodicity: -2.52846e-06
  constraint.eigenvalue: -0.273354
  constraint.phase_velocity: -0.395766
  constraint.torque_q31: -0.883159
  constraint.torque_q32: -0.943934
  constraint.torque_q41: -0.751697
  constraint.torque_q42: -0.99129
  constraint.normal_force: -0.936835
  constraint.friction+: -0.532712
  constraint.friction-: -0.357903
  constraint.torso: -8.42751e-08
  constraint.clearance: 1.40246e-07
  constraint.corner_current_back: -4.58538
  constraint.corner_target_near: -3.23141
  constraint.clearance_mid: -4.70948
  constraint.swing_descent: -32.4498
  constraint.impact_friction+: -0.0700251
  constraint.impact_friction-: -0.850656
  constraint.liftoff: -0.366739
