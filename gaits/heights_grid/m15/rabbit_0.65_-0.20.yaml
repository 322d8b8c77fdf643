format: rcbf-gait-1
model:
  file: models/rabbit.yaml
  load_mass: 15
  load_position: 0.23999999999999999
  rotor_inertia: false
  femur_length: 0.40000000000000002
  tibia_length: 0.40000000000000002
phase:
  theta_plus: -0.15483127694249443
  theta_minus: 0.7296992463972638
bezier:
  degree: 5
  coefficients:
    q31: [-0.11121414157686489, 0.11707222403180025, 0.14638156297705537, 0.37530132904803587, 0.5335099389294512, 0.67619489315338799]
    q32: [0.67619489315338799, 0.56536913759250496, -0.14419875883330699, -0.56991326988089264, -0.4930688363444467, -0.11121414157686489]
    q41: [0.11769231398520827, -0.037145202647926978, 1.2308927941288823e-16, 0, 0.16309538509134755, 0.31193529120421898]
    q42: [0.31193529120421898, 0.70856775695942509, 1.8, 1.8, 1.3850484018051952, 0.11769231398520827]
properties:
  dtheta_plus: 1.3390173285047275
  step_length: 0.64999999999999991
  step_height: -0.20000000000000001
  step_duration: 0.58099455335950467
  speed: 1.1187712453438379
  max_abs_torque: 43.880464850680795
  min_normal_force_mg: 0.19708559566294065
  max_friction_ratio: 0.41473040335241512
  swing_clearance_mid: 0.25313617523954074
  cost_of_transport: 0.21414783102698259
  torque_cost: 151.58300970542982
  zero_dynamics_eigenvalue: 0.30580885523368656
  impact_friction_ratio: 0.25555180051478599
  liftoff_velocity: 0.78391164200673502
provenance:
  command: rcbf gait library --clearance-floor 0.06 --descent-rate 0.1 --speed-min 0.3 --friction 0.5 --torso-max 0.6 --reach-r1 0.5 --step-first 0.3 --step-spacing 0.05 --step-count 8 --max-seconds 60 --height-min -0.2 --height-max 0.2 --height-spacing 0.05 --out gaits/heights_grid --loads 0,5,10,15,20 (load 15 kg) (step 0.65 m, height -0.2 m, degree 5, started from rabbit_0.65_-0.15.yaml)
  rcbf_version: 0.1.0
  git: 1323ce1-dirty
  date: 2026-12-22T11:14:50Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 151.583
  max_constraint_violation: 7.27552e-06
  feasible: true
  evaluations: 564
  seconds: 0.0912193
  nlopt_status: 3
  settings.step_length: 0.65
  settings.step_height: -0.2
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
  constraint.periodicity: -5.50512e-06
  constraint.eigenvalue: -0.594191
  constraint.phase_velocity: -28.8849
  constraint.torque_q31: -0.995347
  constraint.torque_q32: -0.996259
  constraint.torque_q41: -0.996401
  constraint.torque_q42: -0.914422
  constraint.normal_force: 7.27552e-06
  constraint.friction+: -0.037201
  constraint.friction-: -0.145044
  constraint.torso: -0.829228
  constraint.reach: -0.4
  constraint.clearance: -2.47089e-07
  constraint.corner_previous_front: -0.0574532
  constraint.corner_current_front: -3.87838
  constraint.clearance_mid: -4.06272
  constraint.swing_descent: -4.29027
  constraint.impact_friction+: -0.732027
  constraint.impact_friction-: -0.236837
  constraint.liftoff: -0.266413
  constraint.speed_min: -2.72925
