format: rcbf-gait-1
model:
  file: models/rabbit.yaml
  load_mass: 5
  load_position: 0
  rotor_inertia: false
  femur_length: 0.40000000000000002
  tibia_length: 0.40000000000000002
phase:
  theta_plus: -0.23599197265383143
  theta_minus: 0.27185557114421566
bezier:
  degree: 5
  coefficients:
    q31: [-0.5008017006276072, -0.3261034298183581, -0.17861543710543865, 0.074374616632168239, 0.012491442355710343, 0.12026085548047252]
    q32: [0.12026085548047252, 0.15004922583526789, 0.071131440859456857, -0.74390731529287313, -0.84349065931876921, -0.5008017006276072]
    q41: [0.27711121677465878, 0.12093813874203069, 1.1520622179780529e-16, 7.7081972769523156e-17, 6.4545788872709594e-16, 0.050681192154593442]
    q42: [0.050681192154593442, 0.15106632166827286, 0.52408820855407845, 1.8, 1.1626426170582191, 0.27711121677465878]
properties:
  dtheta_plus: 0.95262852606209192
  step_length: 0.40000000000000008
  step_duration: 0.84331830932476226
  speed: 0.47431675036235921
  max_abs_torque: 18.848535657305359
  min_normal_force_mg: 0.86988783940878178
  max_friction_ratio: 0.36103051727943081
  swing_clearance_mid: 0.10682504547703175
  cost_of_transport: 0.1298118420790515
  torque_cost: 161.46484127603213
  zero_dynamics_eigenvalue: 0.66570011137266583
  impact_friction_ratio: 0.38595898894771957
  liftoff_velocity: 0.43542479979179755
provenance:
  command: rcbf gait grid --clearance-floor 0.06 --descent-rate 0.1 --out gaits/grid (load 5 kg at 0 m) (step 0.4 m, degree 5, started from the neighbouring load's rabbit_0.40.yaml)
  rcbf_version: 0.1.0
  git: ac2c052-dirty
  date: 2026-12-17T05:56:31Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 161.464
  max_constraint_violation: 2.28987e-06
  feasible: true
  evaluations: 569
  seconds: 0.235219
  nlopt_status: 3
  settings.step_length: 0.4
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
  constraint.periodicity: -2.28987e-06
  constraint.eigenvalue: -0.2343
  constraint.phase_velocity: -3.21289
  constraint.torque_q31: -0.98421
  constraint.torque_q32: -0.989612
  constraint.torque_q41: -0.994655
  constraint.torque_q42: -0.996054
  constraint.normal_force: -0.669887
  constraint.friction+: -0.207876
  constraint.friction-: -0.388353
  constraint.clearance: -0.00151792
  constraint.clearance_mid: -1.1365
  constraint.swing_descent: -3.47863
  constraint.impact_friction+: -0.919826
  constraint.impact_friction-: -0.199684
  constraint.liftoff: -0.351283
