format: rcbf-gait-1
model:
  file: models/rabbit.yaml
  load_mass: 10
  load_position: 0.41999999999999998
  rotor_inertia: false
  femur_length: 0.40000000000000002
  tibia_length: 0.40000000000000002
phase:
  theta_plus: -0.37247501604890554
  theta_minus: 0.40096838591769091
bezier:
  degree: 5
  coefficients:
    q31: [-0.80314982680113689, -0.93504246804398616, -0.13623190140438485, 0.0043221046855476536, -0.087070550044395512, 0.11320420944159348]
    q32: [0.11320420944159348, -0.016241746286749237, 0.78653045059404914, -0.84876878958708568, -1.2153732699877478, -0.80314982680113689]
    q41: [0.30467675328283733, 0.55709236686874575, 0, 1.5018380537018926e-16, 0, 0.018855484730569475]
    q42: [0.018855484730569475, 0.22590320219820667, 1.0458832498118478e-16, 1.8, 1.2935551611576537, 0.30467675328283733]
properties:
  dtheta_plus: 0.88096878530774692
  step_length: 0.60000000000000009
  step_duration: 1.1585811737011664
  speed: 0.51787480551169263
  max_abs_torque: 48.444492292685595
  min_normal_force_mg: 0.47746979142358875
  max_friction_ratio: 0.60000001993288421
  swing_clearance_mid: 0.1107582398406865
  cost_of_transport: 0.19880965215562563
  torque_cost: 1008.3203764614861
  zero_dynamics_eigenvalue: 0.47926058460670573
  impact_friction_ratio: 0.45575840090575698
  liftoff_velocity: 0.41541428555741278
provenance:
  command: rcbf gait grid --clearance-floor 0.06 --descent-rate 0.1 --out gaits/grid (load 10 kg at 0.42 m) (step 0.6 m, degree 5, started from the neighbouring load's rabbit_0.60.yaml)
  rcbf_version: 0.1.0
  git: ac2c052-dirty
  date: 2026-12-17T05:56:52Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 1008.32
  max_constraint_violation: 2.38845e-06
  feasible: true
  evaluations: 614
  seconds: 0.283516
  nlopt_status: 3
  settings.step_length: 0.6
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
  constraint.periodicity: -2.38845e-06
  constraint.eigenvalue: -0.420739
  constraint.phase_velocity: -2.53466
  constraint.torque_q31: -0.895797
  constraint.torque_q32: -0.927202
  constraint.torque_q41: -0.991654
  constraint.torque_q42: -0.995526
  constraint.normal_force: -0.277468
  constraint.friction+: 3.9652e-07
  constraint.friction-: -0.500228
  constraint.clearance: -0.111546
  constraint.clearance_mid: -1.21516
  constraint.swing_descent: -3.18799
  constraint.impact_friction+: -0.960688
  constraint.impact_friction-: -0.131253
  constraint.liftoff: -0.228971
