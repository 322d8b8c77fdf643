format: rcbf-gait-1
model:
  file: models/rabbit.yaml
  load_mass: 0
  rotor_inertia: false
  femur_length: 0.40000000000000002
  tibia_length: 0.40000000000000002
phase:
  theta_plus: -0.079927026892503431
  theta_minus: 0.44854037237760852
bezier:
  degree: 5
  coefficients:
    q31: [0.053468863979640679, 0.25311987503164202, 0.17498161496479717, 0.37459570584478313, 0.14443875018025193, 0.060991519031401376]
    q32: [0.060991519031401376, -0.076758766455147676, -0.48762932570455148, -0.18674981368429308, -0.14916049497449138, 0.053468863979640679]
    q41: [0.15811051156329722, -0.18100194785824278, 0, 0.39925083756353419, 0.89547505919789327, 1.2]
    q42: [1.2, 1.5173003742306537, 1.8, 1.8, 1.0320621224690403, 0.15811051156329722]
properties:
  dtheta_plus: 0.56807790451848095
  step_length: 0.34999999999999998
  step_height: -0.20000000000000001
  step_duration: 0.68670264159714745
  speed: 0.50968203527798095
  max_abs_torque: 25.357803179681007
  min_normal_force_mg: 0.19891237198238876
  max_friction_ratio: 0.2187895012102723
  swing_clearance_mid: 0.24568559093272363
  cost_of_transport: 0.36997989931169284
  torque_cost: 305.01572653916605
  zero_dynamics_eigenvalue: 0.2134367475513835
  impact_friction_ratio: 0.16253789608552635
  liftoff_velocity: 0.58914762649033359
provenance:
  command: rcbf gait library --clearance-floor 0.06 --descent-rate 0.1 --step-first 0.3 --step-spacing 0.05 --step-count 8 --max-seconds 60 --height-min -0.2 --height-max 0.2 --height-spacing 0.05 --out gaits/heights (step 0.35 m, height -0.2 m, degree 5, started from rabbit_0.35_-0.15.yaml)
  rcbf_version: 0.1.0
  git: 90ac1b8-dirty
  date: 2026-12-22T07:15:50Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 305.016
  max_constraint_violation: 3.6896e-06
  feasible: true
  evaluations: 782
  seconds: 0.12411
  nlopt_status: 3
  settings.step_length: 0.35
  settings.step_height: -0.2
  settings.stone_width: 0.05
  settings.corner_clearance: 0.02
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
  constraint.periodicity: -1.30643e-06
  constraint.eigenvalue: -0.686563
  constraint.phase_velocity: -4.31013
  constraint.torque_q31: -0.9944
  constraint.torque_q32: -0.994965
  constraint.torque_q41: -0.988365
  constraint.torque_q42: -0.971421
  constraint.normal_force: 3.6896e-06
  constraint.friction+: -0.123134
  constraint.friction-: -0.10433
  constraint.clearance: -1.00667e-06
  constraint.corner_previous_front: -0.195287
  constraint.corner_current_front: -2.95874
  constraint.clearance_mid: -3.91371
  constraint.swing_descent: -9.14102
  constraint.impact_friction+: -0.752661
  constraint.impact_friction-: -0.431796
  constraint.liftoff: -0.291133
