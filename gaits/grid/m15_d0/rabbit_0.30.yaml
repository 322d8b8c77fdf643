format: rcbf-gait-1
model:
  file: models/rabbit.yaml
  load_mass: 15
  load_position: 0
  rotor_inertia: false
  femur_length: 0.40000000000000002
  tibia_length: 0.40000000000000002
phase:
  theta_plus: -0.17445640854779526
  theta_minus: 0.20502426632875337
bezier:
  degree: 5
  coefficients:
    q31: [-0.32662806898659569, -0.073050459913645949, -0.0015790176439233125, 0.052391941540802435, 0.072902828738524286, 0.10813479292279285]
    q32: [0.10813479292279285, 0.098234921561265953, -0.35178197805835143, -0.80661487392332432, -0.74657412904578058, -0.32662806898659569]
    q41: [0.26683782453012894, -0.04159471945486487, 1.8991817070256066e-19, 3.6632001120863662e-19, 2.8400158967217408e-18, 0.15627345046444918]
    q42: [0.15627345046444918, 0.34713571100136442, 1.7999999999999967, 1.8, 1.3144239378721465, 0.26683782453012894]
properties:
  dtheta_plus: 0.80040873848773186
  step_length: 0.29999999999999993
  step_duration: 0.74645279766376116
  speed: 0.40190083142421901
  max_abs_torque: 18.914467609301752
  min_normal_force_mg: 0.76562522222591878
  max_friction_ratio: 0.27718987871938128
  swing_clearance_mid: 0.20383585576062441
  cost_of_transport: 0.18386362768989892
  torque_cost: 117.42150260273696
  zero_dynamics_eigenvalue: 0.71345858661735029
  impact_friction_ratio: 0.27822628375806085
  liftoff_velocity: 0.44842073419065936
provenance:
  command: rcbf gait grid --clearance-floor 0.06 --descent-rate 0.1 --out gaits/grid (load 15 kg at 0 m) (step 0.3 m, degree 5, started from the neighbouring load's rabbit_0.30.yaml)
  rcbf_version: 0.1.0
  git: ac2c052-dirty
  date: 2026-12-17T05:56:36Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 117.422
  max_constraint_violation: 3.17394e-07
  feasible: true
  evaluations: 546
  seconds: 0.250382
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
  constraint.periodicity: 1.56092e-07
  constraint.eigenvalue: -0.186541
  constraint.phase_velocity: -2.29555
  constraint.torque_q31: -0.994115
  constraint.torque_q32: -0.997318
  constraint.torque_q41: -0.999002
  constraint.torque_q42: -0.9841
  constraint.normal_force: -0.565626
  constraint.friction+: -0.368272
  constraint.friction-: -0.409454
  constraint.clearance: 3.17394e-07
  constraint.clearance_mid: -3.07672
  constraint.swing_descent: -5.92356
  constraint.impact_friction+: -0.846089
  constraint.impact_friction-: -0.309999
  constraint.liftoff: -0.458586
