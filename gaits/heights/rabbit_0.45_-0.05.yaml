format: rcbf-gait-1
model:
  file: models/rabbit.yaml
  load_mass: 0
  rotor_inertia: false
  femur_length: 0.40000000000000002
  tibia_length: 0.40000000000000002
phase:
  theta_plus: -0.18538138878031007
  theta_minus: 0.39206308660284428
bezier:
  degree: 5
  coefficients:
    q31: [-0.18729508556647534, 0.034934566456671895, 0.13382610009299936, 0.18452091552154382, 0.33418750599774794, 0.35054598607562432]
    q32: [0.35054598607562432, 0.25315437110836048, -0.18296592375712825, -0.72256475265101183, -0.47915980265792257, -0.18729508556647534]
    q41: [0.17898566452081785, -0.018195187108493799, 0, 3.3707676135984882e-17, 0.0022423612503000762, 0.25819247200292733]
    q42: [0.25819247200292733, 0.65173962207321035, 1.8, 1.8, 1.0397475621389296, 0.17898566452081785]
properties:
  dtheta_plus: 1.1107067727984028
  step_length: 0.44999999999999984
  step_height: -0.050000000000000003
  step_duration: 0.61982012259867281
  speed: 0.72601708720478286
  max_abs_torque: 10.920289589523568
  min_normal_force_mg: 0.2745774851499368
  max_friction_ratio: 0.60002817549806808
  swing_clearance_mid: 0.21636288002044685
  cost_of_transport: 0.10856112920683612
  torque_cost: 53.271865601017019
  zero_dynamics_eigenvalue: 0.49608232034993138
  impact_friction_ratio: 0.36035868689621386
  liftoff_velocity: 0.6758478984160301
provenance:
  command: rcbf gait library --clearance-floor 0.06 --descent-rate 0.1 --step-first 0.3 --step-spacing 0.05 --step-count 8 --max-seconds 60 --height-min -0.2 --height-max 0.2 --height-spacing 0.05 --out gaits/heights (step 0.45 m, height -0.05 m, degree 5, started from rabbit_0.45.yaml)
  rcbf_version: 0.1.0
  git: 90ac1b8-dirty
  date: 2026-12-22T07:15:53Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 53.2719
  max_constraint_violation: 7.65841e-06
  feasible: true
  evaluations: 648
  seconds: 0.100719
  nlopt_status: 3
  settings.step_length: 0.45
  settings.step_height: -0.05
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
  constraint.periodicity: 6.05341e-07
  constraint.eigenvalue: -0.403918
  constraint.phase_velocity: -11.1566
  constraint.torque_q31: -0.997866
  constraint.torque_q32: -0.99809
  constraint.torque_q41: -0.997476
  constraint.torque_q42: -0.9947
  constraint.normal_force: -0.0745778
  constraint.friction+: 7.65841e-06
  constraint.friction-: -0.329501
  constraint.clearance: 8.13997e-07
  constraint.corner_previous_front: -0.546993
  constraint.corner_current_front: -3.01503
  constraint.clearance_mid: -3.32726
  constraint.swing_descent: -3.57648
  constraint.impact_friction+: -0.903486
  constraint.impact_friction-: -0.22545
  constraint.liftoff: -0.392625
