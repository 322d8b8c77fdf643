format: rcbf-gait-1
model:
  file: models/rabbit.yaml
  load_mass: 15
  load_position: 0.23999999999999999
  rotor_inertia: false
  femur_length: 0.40000000000000002
  tibia_length: 0.40000000000000002
phase:
  theta_plus: -0.4633424130267022
  theta_minus: 0.43582024252417517
bezier:
  degree: 5
  coefficients:
    q31: [-1.3353988454907557, -2.1740038755169637, -0.32923309768201281, 0.23268491999150065, 0.27475367016052127, 0.055787062256875242]
    q32: [0.055787062256875242, -0.45157451313611996, 1.3565450417304994, -1.5, -1.5, -1.3353988454907557]
    q41: [1.0168984911445555, 1.6808041804147176, 0, 6.7722401715349448e-18, 1.4958178332037317e-17, 0.032851986751048425]
    q42: [0.032851986751048425, 0.12949047223133647, 1.799996837669477, 0.7779947610328628, 1.5464772761517376, 1.0168984911445555]
properties:
  dtheta_plus: 0.72455657385471062
  step_length: 0.65000000000000002
  step_height: 0.10000000000000001
  step_duration: 1.3882691498500912
  speed: 0.46820892048936524
  max_abs_torque: 121.92738103322216
  min_normal_force_mg: 0.96195644308864769
  max_friction_ratio: 0.40210334069432313
  swing_clearance_mid: 0.15438458206295402
  cost_of_transport: 0.66854770383046236
  torque_cost: 8247.7533202311879
  zero_dynamics_eigenvalue: 0.37446105446390815
  impact_friction_ratio: 0.0037262249675910444
  liftoff_velocity: 0.072090528631985534
provenance:
  command: rcbf gait library --clearance-floor 0.06 --descent-rate 0.1 --speed-min 0.3 --friction 0.5 --torso-max 0.6 --reach-r1 0.5 --touchdown-forward 0 --contact-pull-mass 200 --step-first 0.3 --step-spacing 0.05 --step-count 8 --max-seconds 60 --height-min -0.2 --height-max 0.2 --height-spacing 0.05 --out gaits/heights_grid_pull --loads 0,5,10,15,20 (load 15 kg) (step 0.65 m, height 0.1 m, degree 5, started from rabbit_0.65_+0.05.yaml)
  rcbf_version: 0.1.0
  git: 36f80cc-dirty
  date: 2026-12-22T13:43:06Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 8247.74
  max_constraint_violation: 3.65269e-06
  feasible: true
  evaluations: 3574
  seconds: 0.867659
  nlopt_status: 3
  settings.step_length: 0.65
  settings.step_height: 0.1
  settings.stone_width: 0.05
  settings.corner_clearance: 0.02
  settings.speed: free
  settings.reach_R1: 0.5
  settings.speed_min: 0.3
  settings.contact_pull_mass: 200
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
  constraint.periodicity: -3.65269e-06
  constraint.eigenvalue: -0.525539
  constraint.phase_velocity: -1.67066
  constraint.torque_q31: -0.637528
  constraint.torque_q32: -0.853489
  constraint.torque_q41: -0.345944
  constraint.torque_q42: -0.979487
  constraint.normal_force: -0.761956
  constraint.friction+: -0.174225
  constraint.friction-: -0.187967
  constraint.torso: 6.47538e-08
  constraint.contact_pull: -0.201351
  constraint.reach: -0.37343
  constraint.clearance: -2.2165e-09
  constraint.corner_current_back: -2.1875
  constraint.corner_target_near: -1.93753
  constraint.clearance_mid: -2.08769
  constraint.swing_descent: -12.4183
  constraint.touchdown_forward: -2.52945e-08
  constraint.impact_friction+: -0.49627
  constraint.impact_friction-: -0.503723
  constraint.liftoff: -0.064239
  constraint.speed_min: -0.560748
