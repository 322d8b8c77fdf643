format: rcbf-gait-1
model:
  file: models/compact.urdf
  load_mass: 10
  load_position: 0.17999999999999999
  rotor_inertia: false
  femur_length: 0.29999999999999999
  tibia_length: 0.35999999999999999
phase:
  theta_plus: -0.20540249066264585
  theta_minus: 0.23400644662898784
bezier:
  degree: 5
  coefficients:
    q31: [-0.36123178351059226, -0.11308986462396359, 0.028770217709065179, -0.0046202376683166313, 0.064634543629859154, 0.17331723506585955]
    q32: [0.17331723506585955, 0.17407991341764967, -0.082786941022968269, -0.97186978821976122, -0.87367472979920857, -0.36123178351059226]
    q41: [0.23460392889268414, -0.017272169001970344, 1.4008584549102863e-17, 0.0091014292684579168, 8.9993619495620738e-17, 0.060268352532473743]
    q42: [0.060268352532473743, 0.23236931265500727, 1.5649639935165818, 1.8, 1.3827895466430649, 0.23460392889268414]
properties:
  dtheta_plus: 0.97794056342578861
  step_length: 0.28666666666666663
  step_duration: 0.75491101597339993
  speed: 0.3797357047400241
  max_abs_torque: 13.571011712453224
  min_normal_force_mg: 0.87162830903715227
  max_friction_ratio: 0.30386897438901939
  swing_clearance_mid: 0.15878243142987727
  cost_of_transport: 0.13596708736914545
  torque_cost: 78.502393640031585
  zero_dynamics_eigenvalue: 0.70551886306816558
  impact_friction_ratio: 0.24033228311407859
  liftoff_velocity: 0.37664603273198527
provenance:
  command: rcbf robot init --model models/compact.urdf --out robots/compact/paper --design-load 10 (step 0.286667 m, degree 5, started from rabbit_0.33.yaml)
  rcbf_version: 0.1.0
  git: e4d74ab-dirty
  date: 2026-12-22T08:18:36Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 78.5015
  max_constraint_violation: 4.29178e-06
  feasible: true
  evaluations: 583
  seconds: 0.105871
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
  constraint.periodicity: -4.29178e-06
  constraint.eigenvalue: -0.194481
  constraint.phase_velocity: -2.60301
  constraint.torque_q31: -0.995947
  constraint.torque_q32: -0.996107
  constraint.torque_q41: -0.998652
  constraint.torque_q42: -0.991814
  constraint.normal_force: -0.671624
  constraint.friction+: -0.292266
  constraint.friction-: -0.411743
  constraint.clearance: -4.0854e-07
  constraint.clearance_mid: -2.87274
  constraint.swing_descent: -3.79848
  constraint.impact_friction+: -0.817067
  constraint.impact_friction-: -0.34971
  constraint.liftoff: -0.278208
