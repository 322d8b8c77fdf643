format: rcbf-gait-1
model:
  file: models/rabbit.yaml
  load_mass: 15
  load_position: 0.63
  rotor_inertia: false
  femur_length: 0.40000000000000002
  tibia_length: 0.40000000000000002
phase:
  theta_plus: -0.1722176461528595
  theta_minus: 0.20725567057288893
bezier:
  degree: 5
  coefficients:
    q31: [-0.31204716966270402, -0.073146809182874056, 0.016423108082495842, -0.0094431248259514485, 0.082355948843826632, 0.13143788546922802]
    q32: [0.13143788546922802, 0.10891146510706687, -0.32701465726046297, -0.91962997325468865, -0.69971175113494644, -0.31204716966270402]
    q41: [0.27343348046958549, -0.003757452229041669, 4.3397540983570886e-16, 3.3500491970707906e-16, 1.3850783594025559e-15, 0.14541000365721829]
    q42: [0.14541000365721829, 0.36669881700165219, 1.8, 1.8, 1.1789178903634225, 0.27343348046958549]
properties:
  dtheta_plus: 0.82073633381651645
  step_length: 0.29999999999999999
  step_duration: 0.79979193568582863
  speed: 0.37509755551954566
  max_abs_torque: 19.881583460066977
  min_normal_force_mg: 0.82830085368752404
  max_friction_ratio: 0.29613674532803375
  swing_clearance_mid: 0.19704180206317359
  cost_of_transport: 0.20759339338206781
  torque_cost: 157.68766111723446
  zero_dynamics_eigenvalue: 0.71297639589197848
  impact_friction_ratio: 0.26560707944332368
  liftoff_velocity: 0.45362848592468902
provenance:
  command: rcbf gait grid --clearance-floor 0.06 --descent-rate 0.1 --out gaits/grid (load 15 kg at 0.63 m) (step 0.3 m, degree 5, started from the neighbouring load's rabbit_0.30.yaml)
  rcbf_version: 0.1.0
  git: ac2c052-dirty
  date: 2026-12-17T05:57:01Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 157.686
  max_constraint_violation: 6.84211e-06
  feasible: true
  evaluations: 636
  seconds: 0.29139
  nlopt_status: 3
  settings.step_length: 0.3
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
  constraint.periodicity: -6.84211e-06
  constraint.eigenvalue: -0.187024
  constraint.phase_velocity: -1.37729
  constraint.torque_q31: -0.995123
  constraint.torque_q32: -0.995981
  constraint.torque_q41: -0.998625
  constraint.torque_q42: -0.982432
  constraint.normal_force: -0.628288
  constraint.friction+: -0.297727
  constraint.friction-: -0.445218
  constraint.clearance: -4.18361e-07
  constraint.clearance_mid: -2.94084
  constraint.swing_descent: -5.60886
  constraint.impact_friction+: -0.8366
  constraint.impact_friction-: -0.323187
  constraint.liftoff: -0.389568
