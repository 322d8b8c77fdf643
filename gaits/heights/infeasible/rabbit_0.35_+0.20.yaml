format: rcbf-gait-1
model:
  file: models/rabbit.yaml
  load_mass: 0
  rotor_inertia: false
  femur_length: 0.40000000000000002
  tibia_length: 0.40000000000000002
phase:
  theta_plus: -0.55111921728814472
  theta_minus: 0.0055738114420778584
bezier:
  degree: 5
  coefficients:
    q31: [-1.7510932977462348, -4.0649088474469144, -1.5, -0.25413614128229911, 0.18712471927689553, -0.90169608867979045]
    q32: [-0.90169608867979045, -3.3924440102900464, 0.88874464404518505, -1.1380563878108578, -1.5, -1.7510932977462348]
    q41: [1.199948184825955, 1.9438581838300832, 0, 1.1757121114010156, 2.2198958545948527e-11, 0.61453982415351127]
    q42: [0.61453982415351127, 1.8732893608189003, 1.7999999999963789, 1.8, 1.7999999999961234, 1.199948184825955]
properties:
  dtheta_plus: 0.299017512634702
  step_length: 0.34999999999999981
  step_height: 0.20000000000000001
  step_duration: 156802.43503687819
  speed: 2.2321081934581162e-06
  max_abs_torque: 100603306.5692471
  min_normal_force_mg: -306358.7478920609
  max_friction_ratio: 104.42567831775753
  swing_clearance_mid: 0.28503870212210175
  cost_of_transport: 93356.126736175633
  torque_cost: 22791525722210.633
  zero_dynamics_eigenvalue: 470989.09939104598
  impact_friction_ratio: 0.052216053176000712
  liftoff_velocity: 0.13014839032808312
provenance:
  command: rcbf gait library --clearance-floor 0.06 --descent-rate 0.1 --step-first 0.3 --step-spacing 0.05 --step-count 8 --max-seconds 60 --height-min -0.2 --height-max 0.2 --height-spacing 0.05 --out gaits/heights (step 0.35 m, height 0.2 m, degree 5, started from rabbit_0.35_+0.10.yaml)
  rcbf_version: 0.1.0
  git: 90ac1b8-dirty
  date: 2026-12-22T07:15:50Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 1.87704e+15
  max_constraint_violation: 1.62622e+10
  feasible: false
  evaluations: 1259
  seconds: 0.236111
  nlopt_status: 3
  settings.step_length: 0.35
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
  constraint.periodicity: -5681.05
  constraint.eigenvalue: 470988
  constraint.phase_velocity: 9.59809e+07
  constraint.torque_q31: 1.62622e+10
  constraint.torque_q32: 3.60507e+08
  constraint.torque_q41: 1.53269e+08
  constraint.torque_q42: 5.78849e+07
  constraint.normal_force: 156756
  constraint.friction+: 65239.2
  constraint.friction-: 122867
  constraint.clearance: 0.0902217
  constraint.corner_current_back: -4.51839
  constraint.corner_target_near: -1.56985
  constraint.clearance_mid: -4.70077
  constraint.swing_descent: -26.7032
  constraint.impact_friction+: -0.547039
  constraint.impact_friction-: -0.651329
  constraint.liftoff: -0.197916
