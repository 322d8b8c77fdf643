format: rcbf-gait-1
model:
  file: models/rabbit.yaml
  load_mass: 10
  load_position: 0.41999999999999998
  rotor_inertia: false
  femur_length: 0.40000000000000002
  tibia_length: 0.40000000000000002
phase:
  theta_plus: -0.23736920324910948
  theta_minus: 0.27027166653973278
bezier:
  degree: 5
  coefficients:
    q31: [-0.43349303393120286, -0.24313086670935419, -0.056744951426952107, 0.029737612693189475, 0.045370863029263818, 0.18301272117673212]
    q32: [0.18301272117673212, 0.22275872903264998, 0.31199639484717734, -0.82446671695743956, -0.80974234284873403, -0.43349303393120286]
    q41: [0.26521220295496106, 0.11058191517729268, 2.2153575172549925e-17, 2.4386874513980198e-17, 3.6699197922013878e-16, 0.047482432316775583]
    q42: [0.047482432316775583, 0.16338072296273543, 0.2829113568376519, 1.8, 1.1286287538472268, 0.26521220295496106]
properties:
  dtheta_plus: 0.92446402896634183
  step_length: 0.40000000000000008
  step_duration: 0.91847378415220782
  speed: 0.43550508125740123
  max_abs_torque: 20.717764135813557
  min_normal_force_mg: 0.85166934388816129
  max_friction_ratio: 0.37620095341972942
  swing_clearance_mid: 0.090857269703151888
  cost_of_transport: 0.150899293103298
  torque_cost: 213.81477589976518
  zero_dynamics_eigenvalue: 0.67104980238947287
  impact_friction_ratio: 0.35745384983560785
  liftoff_velocity: 0.42196974512638846
provenance:
  command: rcbf gait grid --clearance-floor 0.06 --descent-rate 0.1 --out gaits/grid (load 10 kg at 0.42 m) (step 0.4 m, degree 5, started from the neighbouring load's rabbit_0.40.yaml)
  rcbf_version: 0.1.0
  git: ac2c052-dirty
  date: 2026-12-17T05:56:51Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 213.813
  max_constraint_violation: 3.95769e-06
  feasible: true
  evaluations: 619
  seconds: 0.313071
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
  constraint.periodicity: -3.95769e-06
  constraint.eigenvalue: -0.22895
  constraint.phase_velocity: -2.0521
  constraint.torque_q31: -0.980923
  constraint.torque_q32: -0.987967
  constraint.torque_q41: -0.994359
  constraint.torque_q42: -0.992927
  constraint.normal_force: -0.651667
  constraint.friction+: -0.190601
  constraint.friction-: -0.464218
  constraint.clearance: -4.3164e-07
  constraint.clearance_mid: -0.817145
  constraint.swing_descent: -3.43181
  constraint.impact_friction+: -0.901586
  constraint.impact_friction-: -0.228393
  constraint.liftoff: -0.316574
