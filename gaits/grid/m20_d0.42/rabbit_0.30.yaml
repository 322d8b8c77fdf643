format: rcbf-gait-1
model:
  file: models/rabbit.yaml
  load_mass: 20
  load_position: 0.41999999999999998
  rotor_inertia: false
  femur_length: 0.40000000000000002
  tibia_length: 0.40000000000000002
phase:
  theta_plus: -0.17324830166325542
  theta_minus: 0.20610768341198354
bezier:
  degree: 5
  coefficients:
    q31: [-0.31210494125250132, -0.065486288249585467, 0.028792784523409935, -0.016536983082619139, 0.065745646244947484, 0.12890527456449366]
    q32: [0.12890527456449366, 0.10890694856167815, -0.29899354273122736, -0.91120014261294802, -0.72644239808123456, -0.31210494125250132]
    q41: [0.26554111131956776, -0.021167688665612583, 5.7470598084175205e-18, 4.7018705289437435e-20, 1.2777800323810738e-19, 0.14223264983605571]
    q42: [0.14223264983605571, 0.36471856776157274, 1.8, 1.7999999999999998, 1.2150266126093197, 0.26554111131956776]
properties:
  dtheta_plus: 0.79898475051060125
  step_length: 0.29999999999999999
  step_duration: 0.81711570668900979
  speed: 0.36714506592415619
  max_abs_torque: 24.022039529896777
  min_normal_force_mg: 0.93844832552152613
  max_friction_ratio: 0.2968157234928866
  swing_clearance_mid: 0.19963871147298667
  cost_of_transport: 0.22562797817585808
  torque_cost: 180.99328223610226
  zero_dynamics_eigenvalue: 0.71375756660700096
  impact_friction_ratio: 0.26118725755641847
  liftoff_velocity: 0.44169217595439347
provenance:
  command: rcbf gait grid --clearance-floor 0.06 --descent-rate 0.1 --out gaits/grid (load 20 kg at 0.42 m) (step 0.3 m, degree 5, started from the neighbouring load's rabbit_0.30.yaml)
  rcbf_version: 0.1.0
  git: ac2c052-dirty
  date: 2026-12-17T05:56:55Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 180.992
  max_constraint_violation: 5.26159e-06
  feasible: true
  evaluations: 607
  seconds: 0.309342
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
  constraint.periodicity: -5.26159e-06
  constraint.eigenvalue: -0.186242
  constraint.phase_velocity: -1.25011
  constraint.torque_q31: -0.993872
  constraint.torque_q32: -0.995568
  constraint.torque_q41: -0.998298
  constraint.torque_q42: -0.974353
  constraint.normal_force: -0.738438
  constraint.friction+: -0.315229
  constraint.friction-: -0.494903
  constraint.clearance: -4.0588e-07
  constraint.clearance_mid: -2.99277
  constraint.swing_descent: -5.54158
  constraint.impact_friction+: -0.833235
  constraint.impact_friction-: -0.327816
  constraint.liftoff: -0.383004
