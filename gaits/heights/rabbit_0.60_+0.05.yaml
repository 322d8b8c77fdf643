format: rcbf-gait-1
model:
  file: models/rabbit.yaml
  load_mass: 0
  rotor_inertia: false
  femur_length: 0.40000000000000002
  tibia_length: 0.40000000000000002
phase:
  theta_plus: -0.40999267679637907
  theta_minus: 0.38366290678071424
bezier:
  degree: 5
  coefficients:
    q31: [-1.2548889936310843, -1.8188281490849292, -0.89986267650336749, 0.85411547578627756, -0.031248182582242687, -0.14268767110314007]
    q32: [-0.14268767110314007, -0.60677929241234052, -0.67015460550894101, -0.41720112653646974, -1.5, -1.2548889936310843]
    q41: [0.68025408432146783, 1.0473903732928418, 2.6205081805679917e-21, 0, 0, 0.043162606419765881]
    q42: [0.043162606419765881, 0.20256019234156081, 1.4526011212051098, 1.6958178668858868, 1.7719384965010907, 0.68025408432146783]
properties:
  dtheta_plus: 0.77960768395597835
  step_length: 0.59999999999999987
  step_height: 0.050000000000000003
  step_duration: 1.2721024233622835
  speed: 0.47166013442073695
  max_abs_torque: 51.797120689142389
  min_normal_force_mg: 0.52786586799780533
  max_friction_ratio: 0.58178334094148021
  swing_clearance_mid: 0.17412115912611387
  cost_of_transport: 0.29027848364756964
  torque_cost: 1579.9024385275713
  zero_dynamics_eigenvalue: 0.39886503043112836
  impact_friction_ratio: 0.33279585170639947
  liftoff_velocity: 0.24743657141699965
provenance:
  command: rcbf gait library --clearance-floor 0.06 --descent-rate 0.1 --step-first 0.3 --step-spacing 0.05 --step-count 8 --max-seconds 60 --height-min -0.2 --height-max 0.2 --height-spacing 0.05 --out gaits/heights (step 0.6 m, height 0.05 m, degree 5, started from rabbit_0.60.yaml)
  rcbf_version: 0.1.0
  git: 90ac1b8-dirty
  date: 2026-12-22T07:15:57Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 1579.9
  max_constraint_violation: 3.16851e-06
  feasible: true
  evaluations: 3026
  seconds: 0.474052
  nlopt_status: 3
  settings.step_length: 0.6
  settings.step_height: 0.05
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
  constraint.periodicity: -3.16851e-06
  constraint.eigenvalue: -0.501135
  constraint.phase_velocity: -3.27752
  constraint.torque_q31: -0.880999
  constraint.torque_q32: -0.989304
  constraint.torque_q41: -0.955122
  constraint.torque_q42: -0.987467
  constraint.normal_force: -0.327865
  constraint.friction+: -0.00961559
  constraint.friction-: -0.388071
  constraint.clearance: -3.23536e-10
  constraint.corner_current_back: -3.36889
  constraint.corner_target_near: -7.45941e-10
  constraint.clearance_mid: -2.48242
  constraint.swing_descent: -9.44514
  constraint.impact_friction+: -0.88507
  constraint.impact_friction-: -0.253533
  constraint.liftoff: -0.194588
