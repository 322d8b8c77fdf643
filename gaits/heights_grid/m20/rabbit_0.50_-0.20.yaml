format: rcbf-gait-1
model:
  file: models/rabbit.yaml
  load_mass: 20
  load_position: 0.23999999999999999
  rotor_inertia: false
  femur_length: 0.40000000000000002
  tibia_length: 0.40000000000000002
phase:
  theta_plus: -0.1177874724298586
  theta_minus: 0.60036994221360063
bezier:
  degree: 5
  coefficients:
    q31: [-0.06661566271220512, 0.1592602818257868, -0.079727648505130019, 0.31941301452221671, 0.23280158624400887, 0.25405353439369521]
    q32: [0.25405353439369521, 0.12631045381623721, -0.84693904756172189, -0.44156928807819584, -0.39770379336619949, -0.06661566271220512]
    q41: [0.11338730407748329, -0.14510983333641611, 9.67990410175072e-17, 0.21790100649040281, 0.64304443893839269, 0.90836373915260105]
    q42: [0.90836373915260105, 1.2763256519461468, 1.8, 1.7999999999999998, 1.2255516155146005, 0.11338730407748329]
properties:
  dtheta_plus: 0.85752030889043462
  step_length: 0.49999999999999994
  step_height: -0.20000000000000001
  step_duration: 0.66489843459702846
  speed: 0.75199455132276305
  max_abs_torque: 38.69686333704103
  min_normal_force_mg: 0.19890356557941252
  max_friction_ratio: 0.30751583431751178
  swing_clearance_mid: 0.23534469305984115
  cost_of_transport: 0.3137135411961291
  torque_cost: 270.18266092177015
  zero_dynamics_eigenvalue: 0.23970254245241934
  impact_friction_ratio: 0.17815640789815176
  liftoff_velocity: 0.68366897265030691
provenance:
  command: rcbf gait library --clearance-floor 0.06 --descent-rate 0.1 --speed-min 0.3 --friction 0.5 --torso-max 0.6 --reach-r1 0.5 --step-first 0.3 --step-spacing 0.05 --step-count 8 --max-seconds 60 --height-min -0.2 --height-max 0.2 --height-spacing 0.05 --out gaits/heights_grid --loads 0,5,10,15,20 (load 20 kg) (step 0.5 m, height -0.2 m, degree 5, started from rabbit_0.50_-0.15.yaml)
  rcbf_version: 0.1.0
  git: 1323ce1-dirty
  date: 2026-12-22T11:15:25Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 270.183
  max_constraint_violation: 2.02747e-06
  feasible: true
  evaluations: 650
  seconds: 0.105552
  nlopt_status: 3
  settings.step_length: 0.5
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
  constraint.periodicity: 4.42266e-07
  constraint.eigenvalue: -0.660297
  constraint.phase_velocity: -9.31588
  constraint.torque_q31: -0.993161
  constraint.torque_q32: -0.988396
  constraint.torque_q41: -0.988455
  constraint.torque_q42: -0.933447
  constraint.normal_force: 2.02747e-06
  constraint.friction+: -0.0877966
  constraint.friction-: -0.0636438
  constraint.torso: -0.820224
  constraint.reach: -0.4
  constraint.clearance: 3.8074e-07
  constraint.corner_previous_front: -0.016654
  constraint.corner_current_front: -4.02135
  constraint.clearance_mid: -3.70689
  constraint.swing_descent: -5.94158
  constraint.impact_friction+: -0.667644
  constraint.impact_friction-: -0.316854
  constraint.liftoff: -0.260975
  constraint.speed_min: -1.50665
