format: rcbf-gait-1
model:
  file: models/rabbit.yaml
  load_mass: 20
  load_position: 0.41999999999999998
  rotor_inertia: false
  femur_length: 0.40000000000000002
  tibia_length: 0.40000000000000002
phase:
  theta_plus: -0.23943089726226618
  theta_minus: 0.26789910338616929
bezier:
  degree: 5
  coefficients:
    q31: [-0.41644420077160349, -0.21497210743259657, 0.012543648086772085, -0.018603362726553652, 0.036524634280029611, 0.19289898624529303]
    q32: [0.19289898624529303, 0.23626360252208026, 0.51808137004734744, -0.91390175482676261, -0.8335385858553418, -0.41644420077160349]
    q41: [0.2463408145871353, 0.084277942611011597, 1.303389813856391e-17, 2.0441164532549094e-18, 0, 0.042314441850213207]
    q42: [0.042314441850213207, 0.16798141686171383, 0.055624093756484937, 1.8, 1.1418512920886212, 0.2463408145871353]
properties:
  dtheta_plus: 0.90046773636127497
  step_length: 0.39999999999999997
  step_duration: 1.0142576823689771
  speed: 0.39437709662275339
  max_abs_torque: 23.214693568248769
  min_normal_force_mg: 0.95889695290428956
  max_friction_ratio: 0.37511637480806365
  swing_clearance_mid: 0.078646900482969184
  cost_of_transport: 0.18582127690074671
  torque_cost: 312.93417612712301
  zero_dynamics_eigenvalue: 0.6720486389925262
  impact_friction_ratio: 0.32469280824030539
  liftoff_velocity: 0.41119162062346137
provenance:
  command: rcbf gait grid --clearance-floor 0.06 --descent-rate 0.1 --out gaits/grid (load 20 kg at 0.42 m) (step 0.4 m, degree 5, started from the neighbouring load's rabbit_0.40.yaml)
  rcbf_version: 0.1.0
  git: ac2c052-dirty
  date: 2026-12-17T05:56:54Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 312.931
  max_constraint_violation: 4.91862e-06
  feasible: true
  evaluations: 570
  seconds: 0.251542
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
  constraint.periodicity: -4.91862e-06
  constraint.eigenvalue: -0.227951
  constraint.phase_velocity: -1.02012
  constraint.torque_q31: -0.976047
  constraint.torque_q32: -0.985037
  constraint.torque_q41: -0.992663
  constraint.torque_q42: -0.987741
  constraint.normal_force: -0.758892
  constraint.friction+: -0.215637
  constraint.friction-: -0.603709
  constraint.clearance: -4.27568e-07
  constraint.clearance_mid: -0.572938
  constraint.swing_descent: -3.38432
  constraint.impact_friction+: -0.879494
  constraint.impact_friction-: -0.26185
  constraint.liftoff: -0.291539
