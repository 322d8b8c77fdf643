format: rcbf-gait-1
model:
  file: models/rabbit.yaml
  load_mass: 20
  load_position: 0.23999999999999999
  rotor_inertia: false
  femur_length: 0.40000000000000002
  tibia_length: 0.40000000000000002
phase:
  theta_plus: -0.20557987932593089
  theta_minus: 0.65671654060787721
bezier:
  degree: 5
  coefficients:
    q31: [-0.21454154164580219, 0.01288022970738445, 0.097214860559969418, 0.16684560893126371, 0.44929981926723606, 0.63119576283316392]
    q32: [0.63119576283316392, 0.47012008283345935, -0.16363084993287763, -0.8724279282029832, -0.67556637131738928, -0.21454154164580219]
    q41: [0.1199602717159059, -0.047853927102829125, 4.3292383329759324e-18, 0, 0.0020589422902625044, 0.15307850262558981]
    q42: [0.15307850262558981, 0.656107790272078, 1.7999999999999998, 1.8, 1.3542194283194033, 0.1199602717159059]
properties:
  dtheta_plus: 1.2340338682882641
  step_length: 0.6499999999999998
  step_height: -0.14999999999999999
  step_duration: 0.67051002242535618
  speed: 0.9694113111819449
  max_abs_torque: 35.873283041368751
  min_normal_force_mg: 0.1999994708884201
  max_friction_ratio: 0.50004947725333349
  swing_clearance_mid: 0.23691974107207181
  cost_of_transport: 0.19160679065562594
  torque_cost: 124.03246725122733
  zero_dynamics_eigenvalue: 0.31940629270942072
  impact_friction_ratio: 0.28791725025660703
  liftoff_velocity: 0.73255137067872989
provenance:
  command: rcbf gait library --clearance-floor 0.06 --descent-rate 0.1 --speed-min 0.3 --friction 0.5 --torso-max 0.6 --reach-r1 0.5 --step-first 0.35 --step-spacing 0.05 --step-count 7 --max-seconds 60 --height-min -0.2 --height-max 0.2 --height-spacing 0.05 --out gaits/heights_grid/m20 --fallback gaits/heights_grid/m15 (step 0.65 m, height -0.15 m, degree 5, started from rabbit_0.65_-0.10.yaml)
  rcbf_version: 0.1.0
  git: 62c4aaf-dirty
  date: 2026-12-22T10:59:16Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 124.032
  max_constraint_violation: 9.94172e-06
  feasible: true
  evaluations: 596
  seconds: 0.0970987
  nlopt_status: 3
  settings.step_length: 0.65
  settings.step_height: -0.15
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
  constraint.periodicity: 5.88842e-07
  constraint.eigenvalue: -0.580594
  constraint.phase_velocity: -19.214
  constraint.torque_q31: -0.992481
  constraint.torque_q32: -0.993485
  constraint.torque_q41: -0.999668
  constraint.torque_q42: -0.942805
  constraint.normal_force: 3.154e-07
  constraint.friction+: 9.94172e-06
  constraint.friction-: -0.20001
  constraint.torso: -0.895983
  constraint.reach: -0.4
  constraint.clearance: 8.36263e-07
  constraint.corner_previous_front: -0.150678
  constraint.corner_current_front: -3.72688
  constraint.clearance_mid: -3.73839
  constraint.swing_descent: -3.48339
  constraint.impact_friction+: -0.757159
  constraint.impact_friction-: -0.203804
  constraint.liftoff: -0.267481
  constraint.speed_min: -2.23137
