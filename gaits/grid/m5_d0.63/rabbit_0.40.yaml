format: rcbf-gait-1
model:
  file: models/rabbit.yaml
  load_mass: 5
  load_position: 0.63
  rotor_inertia: false
  femur_length: 0.40000000000000002
  tibia_length: 0.40000000000000002
phase:
  theta_plus: -0.2357673204431239
  theta_minus: 0.27212731412231467
bezier:
  degree: 5
  coefficients:
    q31: [-0.43845950742338058, -0.25495720708428604, -0.073813091845993897, 0.029235838726464011, 0.061144391256320159, 0.18261526517470408]
    q32: [0.18261526517470408, 0.22090093796684157, 0.24301054759653834, -0.82369364362103659, -0.78468567580409421, -0.43845950742338058]
    q41: [0.27940209547336842, 0.13642526663143978, 0, 3.3862668659627786e-21, 1.0448431603340754e-16, 0.053041819408076264]
    q42: [0.053041819408076264, 0.16907458795868122, 0.37081042138373255, 1.8, 1.1114537766675925, 0.27940209547336842]
properties:
  dtheta_plus: 0.94616184841214479
  step_length: 0.39999999999999991
  step_duration: 0.87803741877061225
  speed: 0.45556145039930257
  max_abs_torque: 19.390163319594041
  min_normal_force_mg: 0.78828418666930877
  max_friction_ratio: 0.37870211240408908
  swing_clearance_mid: 0.095112871641864993
  cost_of_transport: 0.13774335225050405
  torque_cost: 182.59920534685403
  zero_dynamics_eigenvalue: 0.6655716539911829
  impact_friction_ratio: 0.37666119906619172
  liftoff_velocity: 0.43017509186404274
provenance:
  command: rcbf gait grid --clearance-floor 0.06 --descent-rate 0.1 --out gaits/grid (load 5 kg at 0.63 m) (step 0.4 m, degree 5, started from the neighbouring load's rabbit_0.40.yaml)
  rcbf_version: 0.1.0
  git: ac2c052-dirty
  date: 2026-12-17T05:56:56Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 182.598
  max_constraint_violation: 4.15367e-06
  feasible: true
  evaluations: 912
  seconds: 0.416596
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
  constraint.periodicity: -4.15367e-06
  constraint.eigenvalue: -0.234428
  constraint.phase_velocity: -2.55746
  constraint.torque_q31: -0.98329
  constraint.torque_q32: -0.991593
  constraint.torque_q41: -0.994614
  constraint.torque_q42: -0.995595
  constraint.normal_force: -0.588282
  constraint.friction+: -0.174444
  constraint.friction-: -0.40814
  constraint.clearance: -4.4535e-07
  constraint.clearance_mid: -0.902257
  constraint.swing_descent: -3.52192
  constraint.impact_friction+: -0.913976
  constraint.impact_friction-: -0.209004
  constraint.liftoff: -0.326151
