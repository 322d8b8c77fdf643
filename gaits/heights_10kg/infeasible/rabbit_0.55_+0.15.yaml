format: rcbf-gait-1
model:
  file: models/rabbit.yaml
  load_mass: 10
  load_position: 0.23999999999999999
  rotor_inertia: false
  femur_length: 0.40000000000000002
  tibia_length: 0.40000000000000002
phase:
  theta_plus: -0.43171027738955192
  theta_minus: 0.3500816393833453
bezier:
  degree: 5
  coefficients:
    q31: [-1.266019437695014, -2.0560660750969451, -1.0105865452520433, 1.3255433242062185, 0.57410626116466368, 0.046811282200036469]
    q32: [0.046811282200036469, -0.64353274592995535, 1.5, -1.5, -1.5, -1.266019437695014]
    q41: [1.2000012, 1.5588365598778335, 0, 0, 0, 0.1379235937556933]
    q42: [0.1379235937556933, 0.31238309239968354, 1.8, 1.8, 1.226223882236356, 1.2000012]
properties:
  dtheta_plus: 0.63916075941090467
  step_length: 0.54999999999999993
  step_height: 0.14999999999999999
  step_duration: 160268.68924807792
  speed: 3.4317370571906389e-06
  max_abs_torque: 148.9060133052902
  min_normal_force_mg: 0.85173421467950539
  max_friction_ratio: 0.60469758697270781
  swing_clearance_mid: 0.2118438767782258
  cost_of_transport: 1.303146354980993
  torque_cost: 2189506087.5677757
  zero_dynamics_eigenvalue: 0.43780793909520838
  impact_friction_ratio: 0.50000140303031548
  liftoff_velocity: 0.077509817092353772
provenance:
  command: rcbf gait library --clearance-floor 0.06 --descent-rate 0.1 --friction 0.5 --torso-max 0.6 --step-first 0.3 --step-spacing 0.05 --step-count 8 --max-seconds 60 --height-min -0.2 --height-max 0.2 --height-spacing 0.05 --out /tmp/heights_t6 (step 0.55 m, height 0.15 m, degree 5, started from rabbit_0.55_+0.10.yaml)
  rcbf_version: 0.1.0
  git: e2a947f-dirty
  date: 2026-12-22T08:27:56Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 20418.6
  max_constraint_violation: 0.715015
  feasible: false
  evaluations: 586
  seconds: 0.250679
  nlopt_status: "stopped: nlopt roundoff-limited"
  settings.step_length: 0.55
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
  constraint.periodicity: -0.00836263
  constraint.eigenvalue: -0.462192
  constraint.phase_velocity: 0.000116462
  constraint.torque_q31: 0.715015
  constraint.torque_q32: -0.402076
  constraint.torque_q41: 0.000602701
  constraint.torque_q42: -0.956135
  constraint.normal_force: -0.339673
  constraint.friction+: 0.0594171
  constraint.friction-: 0.348471
  constraint.torso: 0.00198846
  constraint.clearance: -1.98207e-07
  constraint.corner_current_back: -3.61135
  constraint.corner_target_near: -3.60113
  constraint.clearance_mid: -3.23688
  constraint.swing_descent: -17.0734
  constraint.impact_friction+: 1.25491e-06
  constraint.impact_friction-: -0.894428
  constraint.liftoff: -0.101559
