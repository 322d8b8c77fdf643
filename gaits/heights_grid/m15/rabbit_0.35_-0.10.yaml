format: rcbf-gait-1
model:
  file: models/rabbit.yaml
  load_mass: 15
  load_position: 0.23999999999999999
  rotor_inertia: false
  femur_length: 0.40000000000000002
  tibia_length: 0.40000000000000002
phase:
  theta_plus: -0.11221435808616932
  theta_minus: 0.35926502660619403
bezier:
  degree: 5
  coefficients:
    q31: [-0.086634373152954205, 0.093785898255700481, -0.02653569039653059, 0.21163477006155082, 0.10437102994020933, 0.053709188551919293]
    q32: [0.053709188551919293, -0.10099982151174518, -0.71526988985029794, -0.63474388972003337, -0.33469111570086563, -0.086634373152954205]
    q41: [0.11013140945130968, -0.077448857049011235, 2.8183459602890344e-17, 4.9221547786090422e-18, 0.44960446529814863, 0.77240305542628929]
    q42: [0.77240305542628929, 1.210399143036077, 1.8, 1.8, 0.8723154907993379, 0.11013140945130968]
properties:
  dtheta_plus: 0.73625651861338137
  step_length: 0.35000000000000003
  step_height: -0.10000000000000001
  step_duration: 0.60814812539624641
  speed: 0.57551768291968874
  max_abs_torque: 21.200923275243571
  min_normal_force_mg: 0.20000092529274974
  max_friction_ratio: 0.252707274520934
  swing_clearance_mid: 0.21893719329994779
  cost_of_transport: 0.21545530154149889
  torque_cost: 126.00159743542964
  zero_dynamics_eigenvalue: 0.35698420192773117
  impact_friction_ratio: 0.17579823769479852
  liftoff_velocity: 0.72664846173267239
provenance:
  command: rcbf gait library --clearance-floor 0.06 --descent-rate 0.1 --speed-min 0.3 --friction 0.5 --torso-max 0.6 --step-first 0.35 --step-spacing 0.05 --step-count 7 --max-seconds 60 --height-min -0.2 --height-max 0.2 --height-spacing 0.05 --out gaits/heights_grid/m15 (step 0.35 m, height -0.1 m, degree 5, started from rabbit_0.35_-0.05.yaml)
  rcbf_version: 0.1.0
  git: 5f7d850-dirty
  date: 2026-12-22T10:33:19Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 126
  max_constraint_violation: 9.24882e-06
  feasible: true
  evaluations: 901
  seconds: 0.206686
  nlopt_status: 3
  settings.step_length: 0.35
  settings.step_height: -0.1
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
  constraint.periodicity: -9.24882e-06
  constraint.eigenvalue: -0.543016
  constraint.phase_velocity: -5.87818
  constraint.torque_q31: -0.999038
  constraint.torque_q32: -0.99402
  constraint.torque_q41: -0.980023
  constraint.torque_q42: -0.994814
  constraint.normal_force: 4.05905e-06
  constraint.friction+: -0.0630683
  constraint.friction-: -0.136928
  constraint.torso: -0.865591
  constraint.clearance: -4.15135e-07
  constraint.corner_previous_front: -0.229053
  constraint.corner_current_front: -3.10956
  constraint.clearance_mid: -3.37874
  constraint.swing_descent: -6.78437
  constraint.impact_friction+: -0.665591
  constraint.impact_friction-: -0.319305
  constraint.liftoff: -0.442108
  constraint.speed_min: -0.918408
