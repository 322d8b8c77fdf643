format: rcbf-gait-1
model:
  file: models/rabbit.yaml
  load_mass: 10
  load_position: 0.63
  rotor_inertia: false
  femur_length: 0.40000000000000002
  tibia_length: 0.40000000000000002
phase:
  theta_plus: -0.3037540529397037
  theta_minus: 0.33534604678721208
bezier:
  degree: 5
  coefficients:
    q31: [-0.57045234086589214, -0.46795776984985504, -0.071132582230350169, -0.016143458740143293, 0.024328040909562407, 0.19703116668159071]
    q32: [0.19703116668159071, 0.21320527662766608, 0.60955487656165963, -0.93934161771169, -0.97711394164192655, -0.57045234086589214]
    q41: [0.2906639315951815, 0.31076361176819595, 2.5043973874097884e-18, 3.3204891463013481e-20, 8.9154190960219762e-18, 0.033897115954047395]
    q42: [0.033897115954047395, 0.18904873049741597, 4.7232493869097622e-17, 1.8, 1.199505808956268, 0.2906639315951815]
properties:
  dtheta_plus: 0.9510499974465606
  step_length: 0.5
  step_duration: 1.063817110463477
  speed: 0.47000560066397429
  max_abs_torque: 33.302485685223971
  min_normal_force_mg: 0.5913762134583711
  max_friction_ratio: 0.56618175518767333
  swing_clearance_mid: 0.085055184801857753
  cost_of_transport: 0.17815327781696563
  torque_cost: 514.9589726036786
  zero_dynamics_eigenvalue: 0.56927142553992749
  impact_friction_ratio: 0.38400049911891299
  liftoff_velocity: 0.437836567740847
provenance:
  command: rcbf gait grid --clearance-floor 0.06 --descent-rate 0.1 --out gaits/grid (load 10 kg at 0.63 m) (step 0.5 m, degree 5, started from the neighbouring load's rabbit_0.50.yaml)
  rcbf_version: 0.1.0
  git: ac2c052-dirty
  date: 2026-12-17T05:56:59Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 514.954
  max_constraint_violation: 5.94618e-06
  feasible: true
  evaluations: 548
  seconds: 0.243535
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
  constraint.periodicity: -5.94618e-06
  constraint.eigenvalue: -0.330729
  constraint.phase_velocity: -1.97565
  constraint.torque_q31: -0.950708
  constraint.torque_q32: -0.971613
  constraint.torque_q41: -0.98539
  constraint.torque_q42: -0.992514
  constraint.normal_force: -0.391372
  constraint.friction+: -0.0199971
  constraint.friction-: -0.519932
  constraint.clearance: -0.0601222
  constraint.clearance_mid: -0.701104
  constraint.swing_descent: -3.54974
  constraint.impact_friction+: -0.918602
  constraint.impact_friction-: -0.201644
  constraint.liftoff: -0.26699
