format: rcbf-gait-1
model:
  file: models/compact.urdf
  load_mass: 9.3000000000000007
  load_position: 0.17000000000000001
  rotor_inertia: false
  femur_length: 0.29999999999999999
  tibia_length: 0.35999999999999999
phase:
  theta_plus: -0.31181070302318264
  theta_minus: 0.323876313071845
bezier:
  degree: 5
  coefficients:
    q31: [-0.60735657963676593, -0.55226358310139967, -0.07372640109603415, -0.034728478460672799, -0.067178335117529006, 0.11051672465120893]
    q32: [0.11051672465120893, 0.059167021235449431, 0.77346415817727798, -0.74074477630986391, -1.0437075707392618, -0.60735657963676593]
    q41: [0.18145984094068501, 0.26620334516115762, 1.6668020215188529e-16, 9.1191778859634788e-17, 0.010335994361546799, 0.030826062241112676]
    q42: [0.030826062241112676, 0.26794734695372252, 0, 1.2056808256956393, 1.0405206761187338, 0.18145984094068501]
properties:
  dtheta_plus: 1.0469521519293277
  step_length: 0.41166666666666668
  step_duration: 1.0236897993162706
  speed: 0.40214004959473237
  max_abs_torque: 25.830466227208696
  min_normal_force_mg: 0.62255995687369803
  max_friction_ratio: 0.54492402067825119
  swing_clearance_mid: 0.053762250162062042
  cost_of_transport: 0.1093746756832133
  torque_cost: 292.80810815003883
  zero_dynamics_eigenvalue: 0.58851024643519456
  impact_friction_ratio: 0.323843531313245
  liftoff_velocity: 0.3802440253944841
provenance:
  command: rcbf robot init --model models/compact.urdf --out robots/compact --adaptive (load 9.3 kg at 0.17 m) (step 0.411667 m, degree 5, started from the neighbouring load's rabbit_0.41.yaml)
  rcbf_version: 0.1.0
  git: 635a951
  date: 2026-12-22T07:45:45Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 292.806
  max_constraint_violation: 3.86297e-06
  feasible: true
  evaluations: 483
  seconds: 0.155664
  nlopt_status: 3
  settings.step_length: 0.411667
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
  constraint.periodicity: -3.86297e-06
  constraint.eigenvalue: -0.31149
  constraint.phase_velocity: -1.76386
  constraint.torque_q31: -0.970346
  constraint.torque_q32: -0.976253
  constraint.torque_q41: -0.989402
  constraint.torque_q42: -0.999106
  constraint.normal_force: -0.422557
  constraint.friction+: -0.0342867
  constraint.friction-: -0.471328
  constraint.clearance: 1.03474e-06
  constraint.clearance_mid: -0.311274
  constraint.swing_descent: -2.07245
  constraint.impact_friction+: -0.878905
  constraint.impact_friction-: -0.262723
  constraint.liftoff: -0.222809
