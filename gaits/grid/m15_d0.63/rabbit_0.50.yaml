format: rcbf-gait-1
model:
  file: models/rabbit.yaml
  load_mass: 15
  load_position: 0.63
  rotor_inertia: false
  femur_length: 0.40000000000000002
  tibia_length: 0.40000000000000002
phase:
  theta_plus: -0.30498925218101969
  theta_minus: 0.33380904690425284
bezier:
  degree: 5
  coefficients:
    q31: [-0.54749279607150936, -0.44275545267383504, -0.015417773153633497, -0.044489302338262177, 0.032542546099580891, 0.21422337741426159]
    q32: [0.21422337741426159, 0.23006493981913478, 0.7351240876643127, -1.0062648912144527, -0.9765235839407399, -0.54749279607150936]
    q41: [0.2775096874296431, 0.30321766962655161, 0, 0, 7.9947333620890575e-20, 0.031673938628646287]
    q42: [0.031673938628646287, 0.20012224417228316, 6.3917906031868922e-17, 1.8, 1.2006051236127966, 0.2775096874296431]
properties:
  dtheta_plus: 0.92468922676674281
  step_length: 0.49999999999999989
  step_duration: 1.1338809100044271
  speed: 0.44096341651791959
  max_abs_torque: 37.878339348868039
  min_normal_force_mg: 0.61062944102816197
  max_friction_ratio: 0.56878443219585828
  swing_clearance_mid: 0.086709138571162803
  cost_of_transport: 0.2014234847241865
  torque_cost: 668.76308007546083
  zero_dynamics_eigenvalue: 0.56989496199208178
  impact_friction_ratio: 0.36904727885380206
  liftoff_velocity: 0.42657832080801222
provenance:
  command: rcbf gait grid --clearance-floor 0.06 --descent-rate 0.1 --out gaits/grid (load 15 kg at 0.63 m) (step 0.5 m, degree 5, started from the neighbouring load's rabbit_0.50.yaml)
  rcbf_version: 0.1.0
  git: ac2c052-dirty
  date: 2026-12-17T05:57:01Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 668.756
  max_constraint_violation: 7.02939e-06
  feasible: true
  evaluations: 567
  seconds: 0.262407
  nlopt_status: 3
  settings.step_length: 0.5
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
  constraint.periodicity: -7.02939e-06
  constraint.eigenvalue: -0.330105
  constraint.phase_velocity: -1.25624
  constraint.torque_q31: -0.937387
  constraint.torque_q32: -0.968417
  constraint.torque_q41: -0.983884
  constraint.torque_q42: -0.990273
  constraint.normal_force: -0.410623
  constraint.friction+: -0.019058
  constraint.friction-: -0.607537
  constraint.clearance: -0.0657275
  constraint.clearance_mid: -0.734183
  constraint.swing_descent: -3.54389
  constraint.impact_friction+: -0.909114
  constraint.impact_friction-: -0.216669
  constraint.liftoff: -0.250605
