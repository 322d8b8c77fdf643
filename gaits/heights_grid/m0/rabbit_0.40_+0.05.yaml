format: rcbf-gait-1
model:
  file: models/rabbit.yaml
  load_mass: 0
  rotor_inertia: false
  femur_length: 0.40000000000000002
  tibia_length: 0.40000000000000002
phase:
  theta_plus: -0.29616869193146822
  theta_minus: 0.22479794453140656
bezier:
  degree: 5
  coefficients:
    q31: [-0.97437931597850858, -0.95717892451081343, -0.56543825626267741, 0.30594762498557598, -0.21076911043275534, -0.21089030114785301]
    q32: [-0.21089030114785301, -0.38171890898613858, -0.72399126135551406, -0.90413295539925087, -1.4999970000014995, -0.97437931597850858]
    q41: [0.62663803945180407, 0.52837222416264096, 0, 0, 0, 0.14159328271624244]
    q42: [0.14159328271624244, 0.37149320238680478, 1.8, 1.8, 1.8, 0.62663803945180407]
properties:
  dtheta_plus: 0.74999642029781322
  step_length: 0.39999999999999991
  step_height: 0.050000000000000003
  step_duration: 1.069146431603206
  speed: 0.37413022966385634
  max_abs_torque: 40.160785549245396
  min_normal_force_mg: 0.48888864518245723
  max_friction_ratio: 0.50001504089561233
  swing_clearance_mid: 0.2137781598214199
  cost_of_transport: 0.29071341001598555
  torque_cost: 960.06672057218304
  zero_dynamics_eigenvalue: 0.50321242618188367
  impact_friction_ratio: 0.19089749038223064
  liftoff_velocity: 0.39839141737848649
provenance:
  command: rcbf gait library --clearance-floor 0.06 --descent-rate 0.1 --speed-min 0.3 --friction 0.5 --torso-max 0.6 --step-first 0.3 --step-spacing 0.05 --step-count 8 --max-seconds 60 --height-min -0.2 --height-max 0.2 --height-spacing 0.05 --out gaits/heights_grid/m0 (step 0.4 m, height 0.05 m, degree 5, started from rabbit_0.40.yaml)
  rcbf_version: 0.1.0
  git: 5f7d850-dirty
  date: 2026-12-22T10:31:47Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 960.067
  max_constraint_violation: 7.18444e-06
  feasible: true
  evaluations: 887
  seconds: 0.226774
  nlopt_status: 3
  settings.step_length: 0.4
  settings.step_height: 0.05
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
  constraint.periodicity: 7.48503e-07
  constraint.eigenvalue: -0.396788
  constraint.phase_velocity: -1.81668
  constraint.torque_q31: -0.942669
  constraint.torque_q32: -0.928316
  constraint.torque_q41: -0.952292
  constraint.torque_q42: -0.970765
  constraint.normal_force: -0.288889
  constraint.friction+: 7.18444e-06
  constraint.friction-: -0.328428
  constraint.torso: -0.304643
  constraint.clearance: 7.60363e-07
  constraint.corner_current_back: -4.20717
  constraint.corner_target_near: -0.168457
  constraint.clearance_mid: -3.27556
  constraint.swing_descent: -13.8458
  constraint.impact_friction+: -0.678643
  constraint.impact_friction-: -0.30362
  constraint.liftoff: -0.37512
  constraint.speed_min: -0.247096
