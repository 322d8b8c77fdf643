format: rcbf-gait-1
model:
  file: models/rabbit.yaml
  load_mass: 10
  load_position: 0.23999999999999999
  rotor_inertia: false
  femur_length: 0.40000000000000002
  tibia_length: 0.40000000000000002
phase:
  theta_plus: -0.25895639769602674
  theta_minus: 0.31599853721214433
bezier:
  degree: 5
  coefficients:
    q31: [-0.54186869783909319, -0.34515438576295188, -0.1428490149284492, 0.090690525510600181, 0.045098663277492464, 0.20294447826453355]
    q32: [0.20294447826453355, 0.19581520562676388, -0.29762596153013382, -0.81926199015991119, -1.1107654784114931, -0.54186869783909319]
    q41: [0.36737309311284544, 0.13309048226700188, 1.0137925587449907e-20, 3.2630620803991836e-18, 0, 0.027656610721934129]
    q42: [0.027656610721934129, 0.14820660312997819, 1.7999968987869122, 1.8, 1.769579927359423, 0.36737309311284544]
properties:
  dtheta_plus: 0.92590344532024205
  step_length: 0.45000000000000012
  step_duration: 0.96118033036648709
  speed: 0.46817437455094429
  max_abs_torque: 42.937313529504891
  min_normal_force_mg: 0.84301943205328456
  max_friction_ratio: 0.3873274586695255
  swing_clearance_mid: 0.22452058749315856
  cost_of_transport: 0.26432341724612129
  torque_cost: 339.40829482579346
  zero_dynamics_eigenvalue: 0.56918621164487049
  impact_friction_ratio: 0.34239127534548797
  liftoff_velocity: 0.50209353918079636
provenance:
  command: rcbf gait library --clearance-floor 0.06 --descent-rate 0.1 --speed-min 0.3 --friction 0.5 --torso-max 0.6 --step-first 0.3 --step-spacing 0.05 --step-count 8 --max-seconds 60 --height-min -0.2 --height-max 0.2 --height-spacing 0.05 --out gaits/heights_grid/m10 (step 0.45 m, degree 5, built-in initial guess)
  rcbf_version: 0.1.0
  git: 5f7d850-dirty
  date: 2026-12-22T10:32:42Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 339.407
  max_constraint_violation: 3.60128e-06
  feasible: true
  evaluations: 4950
  seconds: 1.20758
  nlopt_status: 3
  settings.step_length: 0.45
  settings.speed: free
  settings.speed_min: 0.3
  settings.degree: 5
  settings.torque_limit: 150
  settings.min_normal_fraction: 0.2
  settings.friction: 0.5
  settings.clearance_mid: 0.05
  settings.clearance_floor: 0.06
  settings.max_eigenvalue: 0.9
  settings.samples: 26
  settings.steps: 100
  settings.final_steps: 400
  settings.final_samples: 201
  constraint.periodicity: -3.60128e-06
  constraint.eigenvalue: -0.330814
  constraint.phase_velocity: -2.69544
  constraint.torque_q31: -0.979872
  constraint.torque_q32: -0.985958
  constraint.torque_q41: -0.996818
  constraint.torque_q42: -0.918061
  constraint.normal_force: -0.643018
  constraint.friction+: -0.0949846
  constraint.friction-: -0.359137
  constraint.torso: -0.812152
  constraint.clearance: -0.0790428
  constraint.clearance_mid: -3.49041
  constraint.swing_descent: -6.80224
  constraint.impact_friction+: -0.79697
  constraint.impact_friction-: -0.149111
  constraint.liftoff: -0.349287
  constraint.speed_min: -0.560603
