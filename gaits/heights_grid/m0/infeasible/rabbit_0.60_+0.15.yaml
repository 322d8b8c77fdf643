format: rcbf-gait-1
model:
  file: models/rabbit.yaml
  load_mass: 0
  rotor_inertia: false
  femur_length: 0.40000000000000002
  tibia_length: 0.40000000000000002
phase:
  theta_plus: -0.47150579357669886
  theta_minus: 0.38609667289639604
bezier:
  degree: 5
  coefficients:
    q31: [-1.4598622054788817, -1.9943475492953482, -0.47383985719089544, 0.25140262027691473, -0.24025755294563556, -0.090529178840736912]
    q32: [-0.090529178840736912, -0.0027718001688002702, 1.4999999999995421, -1.4999999999994698, -1.499999999999752, -1.4598622054788817]
    q41: [1.2, 1.4217318110262522, 0, 0, 1.3185685481329006, 0.17653887966990015]
    q42: [0.17653887966990015, -0.90698838325634235, 1.8, 1.8, 1.8, 1.2]
properties:
  dtheta_plus: 0.92036245694831587
  step_length: 0.59999999999999987
  step_height: 0.14999999999999999
  step_duration: 391639.29659518535
  speed: 1.53202195289454e-06
  max_abs_torque: 141.82524323571957
  min_normal_force_mg: 0.36116932393331319
  max_friction_ratio: 0.50457514152254723
  swing_clearance_mid: 0.23893120653507552
  cost_of_transport: 0.79709869908301201
  torque_cost: 1515802543.8362265
  zero_dynamics_eigenvalue: 0.50666390829707864
  impact_friction_ratio: 0.055073205176381139
  liftoff_velocity: 0.073961782528497638
provenance:
  command: rcbf gait library --clearance-floor 0.06 --descent-rate 0.1 --speed-min 0.3 --friction 0.5 --torso-max 0.6 --reach-r1 0.5 --step-first 0.3 --step-spacing 0.05 --step-count 8 --max-seconds 60 --height-min -0.2 --height-max 0.2 --height-spacing 0.05 --out gaits/heights_grid --loads 0,5,10,15,20 (load 0 kg) (step 0.6 m, height 0.15 m, degree 5, started from gaits/heights_grid/m5/rabbit_0.60_+0.15.yaml)
  rcbf_version: 0.1.0
  git: 1323ce1-dirty
  date: 2026-12-22T11:15:06Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 1.50609e+09
  max_constraint_violation: 25.5464
  feasible: false
  evaluations: 847
  seconds: 0.163753
  nlopt_status: "stopped: nlopt roundoff-limited"
  settings.step_length: 0.6
  settings.step_height: 0.15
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
  constraint.periodicity: -0.00229263
  constraint.eigenvalue: -0.393336
  constraint.phase_velocity: 25.5464
  constraint.torque_q31: -0.869382
  constraint.torque_q32: -0.598396
  constraint.torque_q41: -0.100359
  constraint.torque_q42: -0.906446
  constraint.normal_force: -0.159918
  constraint.friction+: -0.236228
  constraint.friction-: 0.00947338
  constraint.torso: -5.68101e-12
  constraint.reach: -0.4
  constraint.clearance: 0.000120873
  constraint.corner_current_back: -3.73667
  constraint.corner_target_near: -0.946002
  constraint.clearance_mid: -3.77862
  constraint.swing_descent: -12.6863
  constraint.impact_friction+: -0.444254
  constraint.impact_friction-: -0.554233
  constraint.liftoff: -0.0838681
  constraint.speed_min: 0.999995
