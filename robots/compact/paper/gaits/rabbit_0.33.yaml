format: rcbf-gait-1
model:
  file: models/compact.urdf
  load_mass: 10
  load_position: 0.17999999999999999
  rotor_inertia: false
  femur_length: 0.29999999999999999
  tibia_length: 0.35999999999999999
phase:
  theta_plus: -0.24089217691439871
  theta_minus: 0.26340331266139561
bezier:
  degree: 5
  coefficients:
    q31: [-0.43600422699207736, -0.22945786662938431, 0.0059565235367240411, -0.018144822979828768, 0.029199933905951728, 0.16789903287226868]
    q32: [0.16789903287226868, 0.16867829950362145, 0.52720130825795819, -0.98220658750409828, -0.93759246358525161, -0.43600422699207736]
    q41: [0.2191630030779938, 0.04949344215780177, 6.4903096959278696e-17, 0.0012758986068357912, 3.4878456071321003e-20, 0.036621264341533767]
    q42: [0.036621264341533767, 0.21103962953160268, 0.12314209815082036, 1.8, 1.3064790692776587, 0.2191630030779938]
properties:
  dtheta_plus: 1.0050278112234461
  step_length: 0.32833333333333325
  step_duration: 0.8633722798020681
  speed: 0.38029172468753009
  max_abs_torque: 14.176227422287216
  min_normal_force_mg: 0.90374156320263654
  max_friction_ratio: 0.35219436715164992
  swing_clearance_mid: 0.074762470785958823
  cost_of_transport: 0.12177314318972847
  torque_cost: 112.71702078249203
  zero_dynamics_eigenvalue: 0.67095522942989561
  impact_friction_ratio: 0.26813915097068941
  liftoff_velocity: 0.36800574123294549
provenance:
  command: rcbf robot init --model models/compact.urdf --out robots/compact/paper --design-load 10 (step 0.328333 m, degree 5, started from rabbit_0.37.yaml)
  rcbf_version: 0.1.0
  git: e4d74ab-dirty
  date: 2026-12-22T08:18:36Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 112.716
  max_constraint_violation: 3.66527e-06
  feasible: true
  evaluations: 685
  seconds: 0.124946
  nlopt_status: 3
  settings.step_length: 0.328333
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
  constraint.periodicity: -3.66527e-06
  constraint.eigenvalue: -0.229045
  constraint.phase_velocity: -2.01096
  constraint.torque_q31: -0.99193
  constraint.torque_q32: -0.991068
  constraint.torque_q41: -0.997044
  constraint.torque_q42: -0.996389
  constraint.normal_force: -0.70374
  constraint.friction+: -0.223951
  constraint.friction-: -0.471857
  constraint.clearance: -3.56877e-07
  constraint.clearance_mid: -0.823475
  constraint.swing_descent: -2.85339
  constraint.impact_friction+: -0.838518
  constraint.impact_friction-: -0.320538
  constraint.liftoff: -0.252699
