format: rcbf-gait-1
model:
  file: models/rabbit.yaml
  load_mass: 5
  load_position: 0.23999999999999999
  rotor_inertia: false
  femur_length: 0.40000000000000002
  tibia_length: 0.40000000000000002
phase:
  theta_plus: -0.10894915431344858
  theta_minus: 0.45308962501806088
bezier:
  degree: 5
  coefficients:
    q31: [-0.066091808140009686, 0.15269917766289975, 0.01786524797984898, 0.2351280501367102, 0.12828270870985387, 0.10176252125301528]
    q32: [0.10176252125301528, 0.0039985713466910572, -0.66484230293078472, -0.51067163413961758, -0.32184523838814733, -0.066091808140009686]
    q41: [0.13895582763339623, -0.10088550574857916, 0, 0.21773666989128143, 0.63940979688472788, 0.9273247275103651]
    q42: [0.9273247275103651, 1.2672237288168362, 1.8, 1.8, 0.991147925656089, 0.13895582763339623]
properties:
  dtheta_plus: 0.79747546113947854
  step_length: 0.39999999999999991
  step_height: -0.14999999999999999
  step_duration: 0.62703214221849635
  speed: 0.63792583038050299
  max_abs_torque: 17.89405392831825
  min_normal_force_mg: 0.19778049273390264
  max_friction_ratio: 0.24974881945064306
  swing_clearance_mid: 0.22765035751520712
  cost_of_transport: 0.24722838092909882
  torque_cost: 169.4533071209535
  zero_dynamics_eigenvalue: 0.27944908229255605
  impact_friction_ratio: 0.18845240395888263
  liftoff_velocity: 0.69451455016796459
provenance:
  command: rcbf gait library --clearance-floor 0.06 --descent-rate 0.1 --speed-min 0.3 --friction 0.5 --torso-max 0.6 --reach-r1 0.5 --step-first 0.3 --step-spacing 0.05 --step-count 8 --max-seconds 60 --height-min -0.2 --height-max 0.2 --height-spacing 0.05 --out gaits/heights_grid --loads 0,5,10,15,20 (load 5 kg) (step 0.4 m, height -0.15 m, degree 5, started from rabbit_0.40_-0.10.yaml)
  rcbf_version: 0.1.0
  git: 1323ce1-dirty
  date: 2026-12-22T11:14:19Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 169.453
  max_constraint_violation: 1.50775e-06
  feasible: true
  evaluations: 614
  seconds: 0.0998471
  nlopt_status: 3
  settings.step_length: 0.4
  settings.step_height: -0.15
  settings.stone_width: 0.05
  settings.corner_clearance: 0.02
  settings.speed: free
  settings.reach_R1: 0.5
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
  constraint.periodicity: 3.39927e-07
  constraint.eigenvalue: -0.620551
  constraint.phase_velocity: -7.36505
  constraint.torque_q31: -0.99736
  constraint.torque_q32: -0.99028
  constraint.torque_q41: -0.990146
  constraint.torque_q42: -0.985769
  constraint.normal_force: 1.50775e-06
  constraint.friction+: -0.0773436
  constraint.friction-: -0.113973
  constraint.torso: -0.812775
  constraint.reach: -0.4
  constraint.clearance: -2.10928e-09
  constraint.corner_previous_front: -0.116679
  constraint.corner_current_front: -3.41062
  constraint.clearance_mid: -3.55301
  constraint.swing_descent: -6.9908
  constraint.impact_friction+: -0.676544
  constraint.impact_friction-: -0.306159
  constraint.liftoff: -0.335072
  constraint.speed_min: -1.12642
