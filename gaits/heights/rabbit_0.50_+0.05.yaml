format: rcbf-gait-1
model:
  file: models/rabbit.yaml
  load_mass: 0
  rotor_inertia: false
  femur_length: 0.40000000000000002
  tibia_length: 0.40000000000000002
phase:
  theta_plus: -0.35091108322166997
  theta_minus: 0.30362055259789228
bezier:
  degree: 5
  coefficients:
    q31: [-1.09326758096426, -1.2795153266994996, -0.75225837999484801, 0.60002013417389377, -0.13782074281591075, -0.1537492647733692]
    q32: [-0.1537492647733692, -0.39590378311577101, -0.7625776957231889, -0.50742969986757214, -1.5, -1.09326758096426]
    q41: [0.64163010715506819, 0.73544293414740758, 7.0473141211557794e-22, 3.7459185059374187e-20, 1.8921732467002718e-16, 0.071656746412410863]
    q42: [0.071656746412410863, 0.23882777610003347, 1.8, 1.8, 1.8, 0.64163010715506819]
properties:
  dtheta_plus: 0.80172242557715967
  step_length: 0.49999999999999989
  step_height: 0.050000000000000003
  step_duration: 1.1905776519875839
  speed: 0.41996420742929769
  max_abs_torque: 41.267861953738773
  min_normal_force_mg: 0.5232919452939544
  max_friction_ratio: 0.51913943905226589
  swing_clearance_mid: 0.21721384302764257
  cost_of_transport: 0.24613605153576829
  torque_cost: 1090.6298540126766
  zero_dynamics_eigenvalue: 0.46534472423183904
  impact_friction_ratio: 0.28992456728899751
  liftoff_velocity: 0.31865767441555837
provenance:
  command: rcbf gait library --clearance-floor 0.06 --descent-rate 0.1 --step-first 0.3 --step-spacing 0.05 --step-count 8 --max-seconds 60 --height-min -0.2 --height-max 0.2 --height-spacing 0.05 --out gaits/heights (step 0.5 m, height 0.05 m, degree 5, started from rabbit_0.50.yaml)
  rcbf_version: 0.1.0
  git: 90ac1b8-dirty
  date: 2026-12-22T07:15:54Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 1090.63
  max_constraint_violation: 3.36572e-06
  feasible: true
  evaluations: 580
  seconds: 0.0895689
  nlopt_status: 3
  settings.step_length: 0.5
  settings.step_height: 0.05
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
  constraint.periodicity: -3.36572e-06
  constraint.eigenvalue: -0.434655
  constraint.phase_velocity: -2.34909
  constraint.torque_q31: -0.924673
  constraint.torque_q32: -0.959938
  constraint.torque_q41: -0.946546
  constraint.torque_q42: -0.98438
  constraint.normal_force: -0.323291
  constraint.friction+: -0.0423131
  constraint.friction-: -0.420546
  constraint.clearance: -6.2106e-08
  constraint.corner_current_back: -4.25488
  constraint.corner_target_near: -3.4119e-08
  constraint.clearance_mid: -3.34428
  constraint.swing_descent: -10.7215
  constraint.impact_friction+: -0.854727
  constraint.impact_friction-: -0.297811
  constraint.liftoff: -0.268757
