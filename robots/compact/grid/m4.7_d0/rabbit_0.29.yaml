format: rcbf-gait-1
model:
  file: models/compact.urdf
  load_mass: 4.7000000000000002
  load_position: 0
  rotor_inertia: false
  femur_length: 0.29999999999999999
  tibia_length: 0.35999999999999999
phase:
  theta_plus: -0.20433025039649771
  theta_minus: 0.23521711952886321
bezier:
  degree: 5
  coefficients:
    q31: [-0.37074893913030432, -0.12920417570560799, 0.00080889934946037196, 0.010221282128049999, 0.075503578933792087, 0.16676414406324358]
    q32: [0.16676414406324358, 0.16557867283519306, -0.15576563019614265, -0.94584357814783726, -0.85354323582057323, -0.37074893913030432]
    q41: [0.24438997890206518, -0.0061468936020479259, 1.4378742175898239e-16, 0.012180362894388294, 1.6868915351799303e-19, 0.064885412799393902]
    q42: [0.064885412799393902, 0.22907302605959357, 1.5854940688886459, 1.8, 1.3672212103658337, 0.24438997890206518]
properties:
  dtheta_plus: 1.0004981773068369
  step_length: 0.28666666666666663
  step_duration: 0.70482132219267291
  speed: 0.40672246658891831
  max_abs_torque: 11.816374156401722
  min_normal_force_mg: 0.73774536731788243
  max_friction_ratio: 0.30851204683958749
  swing_clearance_mid: 0.15856320690795042
  cost_of_transport: 0.1218823423878611
  torque_cost: 63.819718763653555
  zero_dynamics_eigenvalue: 0.69865227423926557
  impact_friction_ratio: 0.2479755018090746
  liftoff_velocity: 0.38888490820085625
provenance:
  command: rcbf robot init --model models/compact.urdf --out robots/compact --adaptive (load 4.7 kg at 0 m) (step 0.286667 m, degree 5, started from the neighbouring load's rabbit_0.29.yaml)
  rcbf_version: 0.1.0
  git: 635a951
  date: 2026-12-22T07:45:36Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 63.818
  max_constraint_violation: 9.84883e-06
  feasible: true
  evaluations: 598
  seconds: 0.191166
  nlopt_status: 3
  settings.step_length: 0.286667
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
  constraint.periodicity: -9.84883e-06
  constraint.eigenvalue: -0.201348
  constraint.phase_velocity: -3.51777
  constraint.torque_q31: -0.995957
  constraint.torque_q32: -0.997863
  constraint.torque_q41: -0.998767
  constraint.torque_q42: -0.993794
  constraint.normal_force: -0.537735
  constraint.friction+: -0.26442
  constraint.friction-: -0.354353
  constraint.clearance: -4.60548e-07
  constraint.clearance_mid: -2.8674
  constraint.swing_descent: -3.93217
  constraint.impact_friction+: -0.823048
  constraint.impact_friction-: -0.341676
  constraint.liftoff: -0.292676
