format: rcbf-gait-1
model:
  file: models/rabbit.yaml
  load_mass: 20
  load_position: 0.23999999999999999
  rotor_inertia: false
  femur_length: 0.40000000000000002
  tibia_length: 0.40000000000000002
phase:
  theta_plus: -0.11080748437900659
  theta_minus: 0.36053026662707038
bezier:
  degree: 5
  coefficients:
    q31: [-0.082597696734299383, 0.094785340957942485, -0.052757348432549568, 0.20335211583033427, 0.10664139765422276, 0.056455043175507688]
    q32: [0.056455043175507688, -0.10505289377458062, -0.76879458069177542, -0.64347073640220143, -0.33925101029922305, -0.082597696734299383]
    q41: [0.10361072043515378, -0.079331095613678168, 0, 4.9362127958374422e-17, 0.44276088012110837, 0.76818074262769365]
    q42: [0.76818074262769365, 1.2185236177101806, 1.8, 1.8, 0.88656247375164821, 0.10361072043515378]
properties:
  dtheta_plus: 0.73084600751101392
  step_length: 0.34999999999999998
  step_height: -0.10000000000000001
  step_duration: 0.60829667938642429
  speed: 0.57537713398836476
  max_abs_torque: 22.006676234094186
  min_normal_force_mg: 0.19994002537671138
  max_friction_ratio: 0.25060617937301799
  swing_clearance_mid: 0.21872150111986155
  cost_of_transport: 0.23316195841818699
  torque_cost: 143.30966975005379
  zero_dynamics_eigenvalue: 0.35921193907161936
  impact_friction_ratio: 0.16816093605013971
  liftoff_velocity: 0.72953828363067463
provenance:
  command: rcbf gait library --clearance-floor 0.06 --descent-rate 0.1 --speed-min 0.3 --friction 0.5 --torso-max 0.6 --reach-r1 0.5 --step-first 0.3 --step-spacing 0.05 --step-count 8 --max-seconds 60 --height-min -0.2 --height-max 0.2 --height-spacing 0.05 --out gaits/heights_grid --loads 0,5,10,15,20 (load 20 kg) (step 0.35 m, height -0.1 m, degree 5, started from rabbit_0.35_-0.05.yaml)
  rcbf_version: 0.1.0
  git: 1323ce1-dirty
  date: 2026-12-22T11:15:18Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 143.308
  max_constraint_violation: 9.51117e-06
  feasible: true
  evaluations: 952
  seconds: 0.153871
  nlopt_status: 3
  settings.step_length: 0.35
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
  constraint.periodicity: -9.51117e-06
  constraint.eigenvalue: -0.540788
  constraint.phase_velocity: -5.61337
  constraint.torque_q31: -0.998844
  constraint.torque_q32: -0.992891
  constraint.torque_q41: -0.978476
  constraint.torque_q42: -0.994128
  constraint.normal_force: 4.73984e-06
  constraint.friction+: -0.0654495
  constraint.friction-: -0.134546
  constraint.torso: -0.866641
  constraint.reach: -0.4
  constraint.clearance: -4.08042e-07
  constraint.corner_previous_front: -0.211768
  constraint.corner_current_front: -3.17847
  constraint.clearance_mid: -3.37443
  constraint.swing_descent: -6.73326
  constraint.impact_friction+: -0.65891
  constraint.impact_friction-: -0.327244
  constraint.liftoff: -0.443163
  constraint.speed_min: -0.91794
