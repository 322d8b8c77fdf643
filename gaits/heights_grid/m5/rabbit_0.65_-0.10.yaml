format: rcbf-gait-1
model:
  file: models/rabbit.yaml
  load_mass: 5
  load_position: 0.23999999999999999
  rotor_inertia: false
  femur_length: 0.40000000000000002
  tibia_length: 0.40000000000000002
phase:
  theta_plus: -0.26786816332396168
  theta_minus: 0.58092039012914931
bezier:
  degree: 5
  coefficients:
    q31: [-0.39686543375012168, -0.24864979007378193, 0.024891395757959039, 0.1682473133064793, 0.31172763716939189, 0.52580441628051566]
    q32: [0.52580441628051566, 0.44877704119792078, 0.0018970206721593875, -0.74533991464681815, -0.7910166258797362, -0.39686543375012168]
    q41: [0.16860846357605139, 0.053922457931882967, 0, 2.0286049451584756e-15, 0, 0.020845870420998749]
    q42: [0.020845870420998749, 0.26090458593010624, 1.8, 1.7999999999999994, 1.3128233181593416, 0.16860846357605139]
properties:
  dtheta_plus: 1.167873435255536
  step_length: 0.64999999999999991
  step_height: -0.10000000000000001
  step_duration: 0.8054802951679908
  speed: 0.80697194444022502
  max_abs_torque: 22.206575980894748
  min_normal_force_mg: 0.38979322097788277
  max_friction_ratio: 0.5000198419330294
  swing_clearance_mid: 0.2427075539794519
  cost_of_transport: 0.15402750851793387
  torque_cost: 143.25970016319624
  zero_dynamics_eigenvalue: 0.37880365489329315
  impact_friction_ratio: 0.40541894110586191
  liftoff_velocity: 0.64591980105947044
provenance:
  command: rcbf gait library --clearance-floor 0.06 --descent-rate 0.1 --speed-min 0.3 --friction 0.5 --torso-max 0.6 --reach-r1 0.5 --step-first 0.3 --step-spacing 0.05 --step-count 8 --max-seconds 60 --height-min -0.2 --height-max 0.2 --height-spacing 0.05 --out gaits/heights_grid --loads 0,5,10,15,20 (load 5 kg) (step 0.65 m, height -0.1 m, degree 5, started from rabbit_0.65_-0.05.yaml)
  rcbf_version: 0.1.0
  git: 1323ce1-dirty
  date: 2026-12-22T11:14:30Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 143.26
  max_constraint_violation: 7.75564e-06
  feasible: true
  evaluations: 547
  seconds: 0.088378
  nlopt_status: 3
  settings.step_length: 0.65
  settings.step_height: -0.1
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
  constraint.periodicity: 3.40105e-07
  constraint.eigenvalue: -0.521196
  constraint.phase_velocity: -12.1824
  constraint.torque_q31: -0.988123
  constraint.torque_q32: -0.992368
  constraint.torque_q41: -0.998563
  constraint.torque_q42: -0.978083
  constraint.normal_force: -0.189793
  constraint.friction+: 7.75564e-06
  constraint.friction-: -0.319822
  constraint.torso: -0.867068
  constraint.reach: -0.4
  constraint.clearance: 1.12836e-06
  constraint.corner_previous_front: -0.522872
  constraint.corner_current_front: -3.3638
  constraint.clearance_mid: -3.85415
  constraint.swing_descent: -2.69151
  constraint.impact_friction+: -0.839083
  constraint.impact_friction-: -0.0876516
  constraint.liftoff: -0.275245
  constraint.speed_min: -1.68991
