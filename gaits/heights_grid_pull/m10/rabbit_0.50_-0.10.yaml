format: rcbf-gait-1
model:
  file: models/rabbit.yaml
  load_mass: 10
  load_position: 0.23999999999999999
  rotor_inertia: false
  femur_length: 0.40000000000000002
  tibia_length: 0.40000000000000002
phase:
  theta_plus: -0.25165745848864118
  theta_minus: 0.41933734292952679
bezier:
  degree: 5
  coefficients:
    q31: [-0.1618619528047559, -0.11350605705723428, -0.22865284920986814, 0.59662347467846355, 0.066212923536717178, 0.12373654340536072]
    q32: [0.12373654340536072, 0.098010001682399595, -0.60128077014213621, -0.40188132626044049, -0.27567075171494088, -0.1618619528047559]
    q41: [0.016699258757636285, -0.011413221424704269, 0, 0.057565621494388035, 0.65779303782631338, 0.78749186917373915]
    q42: [0.78749186917373915, 0.85079372453639401, 1.3313454642262379, 1.1871980975739598, 0, 0.016699258757636285]
properties:
  dtheta_plus: 0.82322292221692928
  step_length: 0.50000000000000011
  step_height: -0.10000000000000001
  step_duration: 1.4300250866712372
  speed: 0.34964421579755833
  max_abs_torque: 58.655754529647353
  min_normal_force_mg: 0.9906849858171316
  max_friction_ratio: 0.5000029068625742
  swing_clearance_mid: 0.083243555629145149
  cost_of_transport: 0.24564482139590646
  torque_cost: 1963.8311069049273
  zero_dynamics_eigenvalue: 0.50545985496575596
  impact_friction_ratio: 0.21626303939186037
  liftoff_velocity: 0.41423896052835263
provenance:
  command: rcbf gait library --clearance-floor 0.06 --descent-rate 0.1 --speed-min 0.3 --friction 0.5 --torso-max 0.6 --reach-r1 0.5 --touchdown-forward 0 --contact-pull-mass 200 --step-first 0.3 --step-spacing 0.05 --step-count 8 --max-seconds 60 --height-min -0.2 --height-max 0.2 --height-spacing 0.05 --out gaits/heights_grid_pull --loads 0,5,10,15,20 (load 10 kg) (step 0.5 m, height -0.1 m, degree 5, started from rabbit_0.50_-0.05.yaml)
  rcbf_version: 0.1.0
  git: 36f80cc-dirty
  date: 2026-12-22T13:41:17Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 1963.83
  max_constraint_violation: 3.1624e-06
  feasible: true
  evaluations: 1615
  seconds: 0.387844
  nlopt_status: 3
  settings.step_length: 0.5
  settings.step_height: -0.1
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
  constraint.periodicity: 1.65307e-07
  constraint.eigenvalue: -0.39454
  constraint.phase_velocity: -1.3179e-05
  constraint.torque_q31: -0.933836
  constraint.torque_q32: -0.989521
  constraint.torque_q41: -0.847162
  constraint.torque_q42: -0.9756
  constraint.normal_force: -0.79088
  constraint.friction+: 3.1624e-06
  constraint.friction-: -0.393026
  constraint.torso: -0.714315
  constraint.contact_pull: 1.49145e-07
  constraint.reach: -0.370826
  constraint.clearance: 7.38511e-07
  constraint.corner_previous_front: -2.12313e-09
  constraint.corner_current_front: -1.32994
  constraint.clearance_mid: -0.664871
  constraint.swing_descent: -5.34743
  constraint.touchdown_forward: -1.59251
  constraint.impact_friction+: -0.700079
  constraint.impact_friction-: -0.277326
  constraint.liftoff: -0.266263
  constraint.speed_min: -0.165478
