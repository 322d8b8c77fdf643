format: rcbf-gait-1
model:
  file: models/rabbit.yaml
  load_mass: 10
  load_position: 0.23999999999999999
  rotor_inertia: false
  femur_length: 0.40000000000000002
  tibia_length: 0.40000000000000002
phase:
  theta_plus: -0.58902743189505924
  theta_minus: 0.13179575987600933
bezier:
  degree: 5
  coefficients:
    q31: [-1.3716011958638572, -2.3387340342161966, -0.66857891337899533, 0.40258892137023405, 0.2988633685095366, -0.2411362487343941]
    q32: [-0.2411362487343941, -1.1734012019546554, 0.98142000835353171, -1.388802938995267, -1.5, -1.3716011958638572]
    q41: [0.95139117760788527, 1.2426908510793551, 3.0343052819976438e-21, 0, 2.3045768853610197e-21, 0.13210766689109646]
    q42: [0.13210766689109646, 0.35105476672791092, 1.8, 0.5545429367862561, 1.8, 0.95139117760788527]
properties:
  dtheta_plus: 0
  step_length: 0.49999999999999989
  step_height: 0.20000000000000001
  step_duration: 720823.1917710721
  speed: 6.9365137763047451e-07
  max_abs_torque: 155.03509065586061
  min_normal_force_mg: 0.42920088734497369
  max_friction_ratio: 1.4868480785664644
  swing_clearance_mid: 0.094843383213015608
  cost_of_transport: 1.5006604658844394
  torque_cost: 11179909561.096502
  zero_dynamics_eigenvalue: 0.44065267267650166
  impact_friction_ratio: 0.12169383755198324
  liftoff_velocity: 0
provenance:
  command: rcbf gait library --clearance-floor 0.06 --descent-rate 0.1 --speed-min 0.3 --friction 0.5 --torso-max 0.6 --step-first 0.3 --step-spacing 0.05 --step-count 8 --max-seconds 60 --height-min -0.2 --height-max 0.2 --height-spacing 0.05 --out gaits/heights_grid/m10 (step 0.5 m, height 0.2 m, degree 5, started from rabbit_0.50_+0.10.yaml)
  rcbf_version: 0.1.0
  git: 5f7d850-dirty
  date: 2026-12-22T10:33:00Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 1.00968e+10
  max_constraint_violation: 244.467
  feasible: false
  evaluations: 869
  seconds: 0.246728
  nlopt_status: 3
  settings.step_length: 0.5
  settings.step_height: 0.2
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
  constraint.periodicity: -0.968394
  constraint.eigenvalue: -0.459347
  constraint.phase_velocity: 244.467
  constraint.torque_q31: 0.0600007
  constraint.torque_q32: -0.496209
  constraint.torque_q41: -0.668864
  constraint.torque_q42: -0.9593
  constraint.normal_force: -0.233463
  constraint.friction+: -0.423327
  constraint.friction-: 0.475115
  constraint.torso: 0.123365
  constraint.clearance: 0.220454
  constraint.corner_current_back: -2.10266
  constraint.corner_target_near: -2.52708
  constraint.clearance_mid: -0.896868
  constraint.swing_descent: -18.0849
  constraint.impact_friction+: -0.617141
  constraint.impact_friction-: -0.375536
  constraint.liftoff: -0.166287
  constraint.speed_min: 0.999997
