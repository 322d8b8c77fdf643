format: rcbf-gait-1
model:
  file: models/rabbit.yaml
  load_mass: 15
  load_position: 0
  rotor_inertia: false
  femur_length: 0.40000000000000002
  tibia_length: 0.40000000000000002
phase:
  theta_plus: -0.36790497761832869
  theta_minus: 0.40725509585952258
bezier:
  degree: 5
  coefficients:
    q31: [-1.1468252165865556, -1.4661305982091617, -0.60478485153930572, 0.37502852985879742, -0.25045956686574483, -0.1999683131440918]
    q32: [-0.1999683131440918, -0.42765434453152018, -0.29199761946147396, -0.53994844044411316, -1.5, -1.1468252165865556]
    q41: [0.35784047793645374, 0.69930682463233751, 9.8261906105096897e-17, 0, 5.8500897286273974e-16, 0.01444681800722877]
    q42: [0.01444681800722877, 0.1368635128443263, 0.82660421644332294, 1.8, 1.5037671723347503, 0.35784047793645374]
properties:
  dtheta_plus: 0.97629539856475012
  step_length: 0.60000000000000009
  step_duration: 1.2161771385097131
  speed: 0.49334918491826935
  max_abs_torque: 58.992595559746078
  min_normal_force_mg: 0.83191958488167883
  max_friction_ratio: 0.59999999082212641
  swing_clearance_mid: 0.14115184772732753
  cost_of_transport: 0.21394023646864305
  torque_cost: 1299.3232945401758
  zero_dynamics_eigenvalue: 0.45258418273194623
  impact_friction_ratio: 0.38506019624565829
  liftoff_velocity: 0.40926088282977796
provenance:
  command: rcbf gait grid --clearance-floor 0.06 --descent-rate 0.1 --out gaits/grid (load 15 kg at 0 m) (step 0.6 m, degree 5, started from the neighbouring load's rabbit_0.60.yaml)
  rcbf_version: 0.1.0
  git: ac2c052-dirty
  date: 2026-12-17T05:56:37Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 1299.32
  max_constraint_violation: 2.28084e-06
  feasible: true
  evaluations: 530
  seconds: 0.249914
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
  constraint.periodicity: -2.28084e-06
  constraint.eigenvalue: -0.447416
  constraint.phase_velocity: -2.10694
  constraint.torque_q31: -0.847158
  constraint.torque_q32: -0.933453
  constraint.torque_q41: -0.980335
  constraint.torque_q42: -0.996227
  constraint.normal_force: -0.631919
  constraint.friction+: 3.48497e-07
  constraint.friction-: -0.589228
  constraint.clearance: -0.086956
  constraint.clearance_mid: -1.82304
  constraint.swing_descent: -4.84412
  constraint.impact_friction+: -0.919265
  constraint.impact_friction-: -0.200583
  constraint.liftoff: -0.263519
