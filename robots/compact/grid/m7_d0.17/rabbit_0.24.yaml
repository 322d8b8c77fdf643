format: rcbf-gait-1
model:
  file: models/compact.urdf
  load_mass: 7
  load_position: 0.17000000000000001
  rotor_inertia: false
  femur_length: 0.29999999999999999
  tibia_length: 0.35999999999999999
phase:
  theta_plus: -0.17371376788536017
  theta_minus: 0.20153355743450488
bezier:
  degree: 5
  coefficients:
    q31: [-0.31752940019217879, -0.064405071746473419, 0.033714783165669171, 0.0088215410407187934, 0.075701832610490502, 0.11753549268619358]
    q32: [0.11753549268619358, 0.064909287366596069, -0.31357035062544042, -0.95320360757112443, -0.80160006462570077, -0.31752940019217879]
    q41: [0.24857194977654934, -0.03991833091042768, 5.0124332850532985e-18, 7.0360043309660668e-16, 5.9602380191297446e-16, 0.13899430626939449]
    q42: [0.13899430626939449, 0.38423709331668321, 1.8, 1.8, 1.3645830443398235, 0.24857194977654934]
properties:
  dtheta_plus: 0.89752241029398183
  step_length: 0.245
  step_duration: 0.65147446583849922
  speed: 0.37606999636534577
  max_abs_torque: 14.765596526036578
  min_normal_force_mg: 0.68403028098849183
  max_friction_ratio: 0.29480807041163076
  swing_clearance_mid: 0.17371766312563586
  cost_of_transport: 0.15311921560655689
  torque_cost: 64.787709007538155
  zero_dynamics_eigenvalue: 0.71090962738312113
  impact_friction_ratio: 0.21197481279833016
  liftoff_velocity: 0.40040796105629062
provenance:
  command: rcbf robot init --model models/compact.urdf --out robots/compact --adaptive (load 7 kg at 0.17 m) (step 0.245 m, degree 5, started from the neighbouring load's rabbit_0.24.yaml)
  rcbf_version: 0.1.0
  git: 635a951
  date: 2026-12-22T07:45:45Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 64.7872
  max_constraint_violation: 3.93764e-06
  feasible: true
  evaluations: 596
  seconds: 0.188706
  nlopt_status: 3
  settings.step_length: 0.245
  settings.speed: free
  settings.degree: 5
  settings.torque_limit: 150
  settings.min_normal_fraction: 0.2
  settings.friction: 0.6
  settings.clearance_mid: 0.041
  settings.clearance_floor: 0.049
  settings.max_eigenvalue: 0.9
  settings.samples: 26
  settings.steps: 100
  settings.final_steps: 400
  settings.final_samples: 201
  constraint.periodicity: -3.93764e-06
  constraint.eigenvalue: -0.18909
  constraint.phase_velocity: -3.06787
  constraint.torque_q31: -0.997489
  constraint.torque_q32: -0.998124
  constraint.torque_q41: -0.999356
  constraint.torque_q42: -0.99031
  constraint.normal_force: -0.484024
  constraint.friction+: -0.25885
  constraint.friction-: -0.36439
  constraint.clearance: -3.86695e-07
  constraint.clearance_mid: -3.23702
  constraint.swing_descent: -5.26456
  constraint.impact_friction+: -0.794325
  constraint.impact_friction-: -0.379591
  constraint.liftoff: -0.325605
