format: rcbf-gait-1
model:
  file: models/rabbit.yaml
  load_mass: 0
  rotor_inertia: false
  femur_length: 0.40000000000000002
  tibia_length: 0.40000000000000002
phase:
  theta_plus: -0.22320270492689176
  theta_minus: 0.22022432521842564
bezier:
  degree: 5
  coefficients:
    q31: [-0.4147497917785925, -0.31984172592702464, -0.16362864648343145, 0.18359118949113679, 0.016071146945938839, 0.022139927667813711]
    q32: [0.022139927667813711, -0.039634262485435987, -0.44281097868695268, -0.60015641886338345, -0.62730668708960602, -0.4147497917785925]
    q41: [0.19814527065278173, 0.17868695363161785, 4.1864306956512255e-16, 0, 8.4372104843053602e-17, 0.21121989205060407]
    q42: [0.21121989205060407, 0.48586087082469998, 1.5028337524399178, 0.86562893775810823, 0.40035162423721793, 0.19814527065278173]
properties:
  dtheta_plus: 0.78596789805857059
  step_length: 0.34999999999999998
  step_duration: 0.99366278830072408
  speed: 0.35223216982749211
  max_abs_torque: 28.118869630803065
  min_normal_force_mg: 0.44644578015994918
  max_friction_ratio: 0.59999995255497518
  swing_clearance_mid: 0.078428202622471299
  cost_of_transport: 0.10677931747732626
  torque_cost: 326.36402277390022
  zero_dynamics_eigenvalue: 0.65658072161217629
  impact_friction_ratio: 0.127025484793448
  liftoff_velocity: 0.36705807466351226
provenance:
  command: rcbf gait library --clearance-floor 0.06 --descent-rate 0.1 --touchdown-forward 0 --out gaits/touchdown (step 0.35 m, degree 5, started from rabbit_0.40.yaml)
  rcbf_version: 0.1.0
  git: 2431fc5
  date: 2026-12-22T10:09:52Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 326.363
  max_constraint_violation: 1.77112e-06
  feasible: true
  evaluations: 554
  seconds: 0.0860353
  nlopt_status: 3
  settings.step_length: 0.35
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
  constraint.periodicity: -1.77112e-06
  constraint.eigenvalue: -0.243419
  constraint.phase_velocity: -0.953444
  constraint.torque_q31: -0.964859
  constraint.torque_q32: -0.983805
  constraint.torque_q41: -0.983883
  constraint.torque_q42: -0.996572
  constraint.normal_force: -0.246444
  constraint.friction+: 1.13237e-06
  constraint.friction-: -0.402442
  constraint.clearance: 6.52044e-10
  constraint.clearance_mid: -0.568564
  constraint.swing_descent: -4.35522
  constraint.touchdown_forward: 1.12273e-09
  constraint.impact_friction+: -0.72123
  constraint.impact_friction-: -0.469204
  constraint.liftoff: -0.355018
