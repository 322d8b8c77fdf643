format: rcbf-gait-1
model:
  file: models/rabbit.yaml
  load_mass: 20
  load_position: 0.23999999999999999
  rotor_inertia: false
  femur_length: 0.40000000000000002
  tibia_length: 0.40000000000000002
phase:
  theta_plus: -0.26521626003200394
  theta_minus: 0.1525979872995098
bezier:
  degree: 5
  coefficients:
    q31: [-1.1251894833093981, -1.7256430599647543, -0.53946132180966899, -0.26242656945535997, -0.014563792900961841, -0.41951304528228323]
    q32: [-0.41951304528228323, -1.1992344589032014, 1.4999999999999714, -1.4999999999999998, -1.4999970000014999, -1.1251894833093981]
    q41: [1.044830776299323, 1.4063348261594233, 0, 6.8878711802634711e-15, 0, 0.46910639490812095]
    q42: [0.46910639490812095, 1.2292409977450041, 1.8, 1.8, 1.8, 1.044830776299323]
properties:
  dtheta_plus: 0.27396462989426479
  step_length: 0.30000000000000004
  step_height: 0.10000000000000001
  step_duration: 0.99999940644186669
  speed: 0.30000017806754575
  max_abs_torque: 119.53796431019475
  min_normal_force_mg: 1.0472397382419378
  max_friction_ratio: 0.23013630655100015
  swing_clearance_mid: 0.38750542219206707
  cost_of_transport: 1.4865417981549816
  torque_cost: 18917.654218947904
  zero_dynamics_eigenvalue: 0.483696032006391
  impact_friction_ratio: 0.2409968218202479
  liftoff_velocity: 0.090663865303897195
provenance:
  command: rcbf gait library --clearance-floor 0.06 --descent-rate 0.1 --speed-min 0.3 --friction 0.5 --torso-max 0.6 --reach-r1 0.5 --step-first 0.3 --step-spacing 0.05 --step-count 8 --max-seconds 60 --height-min -0.2 --height-max 0.2 --height-spacing 0.05 --out gaits/heights_grid --loads 0,5,10,15,20 (load 20 kg) (step 0.3 m, height 0.1 m, degree 5, started from gaits/heights_grid/m15/rabbit_0.30_+0.10.yaml)
  rcbf_version: 0.1.0
  git: 1323ce1-dirty
  date: 2026-12-22T11:15:13Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 18917.6
  max_constraint_violation: 1.01419e-06
  feasible: true
  evaluations: 306
  seconds: 0.0520254
  nlopt_status: 3
  settings.step_length: 0.3
  settings.step_height: 0.1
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
  constraint.periodicity: 4.70183e-07
  constraint.eigenvalue: -0.416304
  constraint.phase_velocity: -0.876414
  constraint.torque_q31: -0.727825
  constraint.torque_q32: -0.906554
  constraint.torque_q41: -0.364919
  constraint.torque_q42: -0.984927
  constraint.normal_force: -0.84724
  constraint.friction+: -0.441162
  constraint.friction-: -0.538859
  constraint.torso: -0.0687668
  constraint.reach: -0.230928
  constraint.clearance: 3.56422e-07
  constraint.corner_current_back: -4.81415
  constraint.corner_target_near: -1.78457
  constraint.clearance_mid: -6.75011
  constraint.swing_descent: -28.2099
  constraint.impact_friction+: -0.251794
  constraint.impact_friction-: -0.720373
  constraint.liftoff: -0.197356
  constraint.speed_min: 1.01419e-06
