format: rcbf-gait-1
model:
  file: models/rabbit.yaml
  load_mass: 10
  load_position: 0.23999999999999999
  rotor_inertia: false
  femur_length: 0.40000000000000002
  tibia_length: 0.40000000000000002
phase:
  theta_plus: -0.3756033750922354
  theta_minus: 0.30421812364008599
bezier:
  degree: 5
  coefficients:
    q31: [-1.1581771390610334, -1.8221638034727266, -0.66857891337899533, 0.40258892137023405, 0.2988633685095366, -0.06871388497031744]
    q32: [-0.06871388497031744, -0.72026488431893343, 0.98142000835353171, -1.388802938995267, -1.5, -1.1581771390610334]
    q41: [0.95139117760788527, 1.1950942738477808, 3.0343052819976438e-21, 0, 2.3045768853610197e-21, 0.13210766689109646]
    q42: [0.13210766689109646, 0.34167650735449751, 1.8, 0.5545429367862561, 1.8, 0.95139117760788527]
properties:
  dtheta_plus: 0.54797737375862232
  step_length: 0.5
  step_height: 0.10000000000000001
  step_duration: 1.3922554780102465
  speed: 0.35912949016697648
  max_abs_torque: 94.259187257771401
  min_normal_force_mg: 0.96931284420063801
  max_friction_ratio: 0.36063946297841959
  swing_clearance_mid: 0.13520637906208827
  cost_of_transport: 0.58393911778340335
  torque_cost: 5992.0976124515173
  zero_dynamics_eigenvalue: 0.4858380617243297
  impact_friction_ratio: 0.11792859574988568
  liftoff_velocity: 0.1234227522648324
provenance:
  command: rcbf gait library --clearance-floor 0.06 --descent-rate 0.1 --speed-min 0.3 --friction 0.5 --torso-max 0.6 --step-first 0.3 --step-spacing 0.05 --step-count 8 --max-seconds 60 --height-min -0.2 --height-max 0.2 --height-spacing 0.05 --out gaits/heights_grid/m10 (step 0.5 m, height 0.1 m, degree 5, started from rabbit_0.50_+0.05.yaml)
  rcbf_version: 0.1.0
  git: 5f7d850-dirty
  date: 2026-12-22T10:32:59Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 5992.09
  max_constraint_violation: 1.8562e-06
  feasible: true
  evaluations: 4733
  seconds: 1.16686
  nlopt_status: 3
  settings.step_length: 0.5
  settings.step_height: 0.1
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
  constraint.periodicity: -1.8562e-06
  constraint.eigenvalue: -0.414162
  constraint.phase_velocity: -1.03066
  constraint.torque_q31: -0.816999
  constraint.torque_q32: -0.852904
  constraint.torque_q41: -0.605119
  constraint.torque_q42: -0.978624
  constraint.normal_force: -0.769313
  constraint.friction+: -0.29664
  constraint.friction-: -0.228197
  constraint.torso: 7.94165e-12
  constraint.clearance: -1.28203e-12
  constraint.corner_current_back: -2.13435
  constraint.corner_target_near: -2.54565
  constraint.clearance_mid: -1.70413
  constraint.swing_descent: -19.0838
  constraint.impact_friction+: -0.379442
  constraint.impact_friction-: -0.613676
  constraint.liftoff: -0.166956
  constraint.speed_min: -0.197142
