format: rcbf-gait-1
model:
  file: models/rabbit.yaml
  load_mass: 5
  load_position: 0.23999999999999999
  rotor_inertia: false
  femur_length: 0.40000000000000002
  tibia_length: 0.40000000000000002
phase:
  theta_plus: -0.2894575331328455
  theta_minus: 0.19268819969408907
bezier:
  degree: 5
  coefficients:
    q31: [-1.1229343049598781, -1.8217029590462577, -0.42668922583357149, -0.20034089428649501, 0.206774900843673, -0.32834350804077506]
    q32: [-0.32834350804077506, -1.1932961913067235, 1.0169414131531498, -1.4999999999999993, -1.4371975780094999, -1.1229343049598781]
    q41: [1.0129929561292663, 1.2132107339384304, 0, 0.1183909916684381, 0, 0.38810282794492929]
    q42: [0.38810282794492929, 0.92141206737669124, 1.8, 1.8, 1.8, 1.0129929561292663]
properties:
  dtheta_plus: 0.32910806192083936
  step_length: 0.35000000000000014
  step_height: 0.10000000000000001
  step_duration: 1.1666491733286126
  speed: 0.30000449835437792
  max_abs_torque: 79.751679275350781
  min_normal_force_mg: 0.81918709257870959
  max_friction_ratio: 0.25790884792637897
  swing_clearance_mid: 0.30106720597161274
  cost_of_transport: 0.8790169246349222
  torque_cost: 7483.4434060255071
  zero_dynamics_eigenvalue: 0.50154619667478906
  impact_friction_ratio: 0.26619583044226425
  liftoff_velocity: 0.12608946950209454
provenance:
  command: rcbf gait library --clearance-floor 0.06 --descent-rate 0.1 --speed-min 0.3 --friction 0.5 --torso-max 0.6 --reach-r1 0.5 --step-first 0.3 --step-spacing 0.05 --step-count 8 --max-seconds 60 --height-min -0.2 --height-max 0.2 --height-spacing 0.05 --out gaits/heights_grid --loads 0,5,10,15,20 (load 5 kg) (step 0.35 m, height 0.1 m, degree 5, started from rabbit_0.35_+0.05.yaml)
  rcbf_version: 0.1.0
  git: 1323ce1-dirty
  date: 2026-12-22T11:14:16Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 7483.37
  max_constraint_violation: 6.24467e-06
  feasible: true
  evaluations: 4822
  seconds: 0.788894
  nlopt_status: 3
  settings.step_length: 0.35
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
  constraint.periodicity: 2.48962e-06
  constraint.eigenvalue: -0.398454
  constraint.phase_velocity: -1.44706
  constraint.torque_q31: -0.848608
  constraint.torque_q32: -0.934245
  constraint.torque_q41: -0.71732
  constraint.torque_q42: -0.988651
  constraint.normal_force: -0.619188
  constraint.friction+: -0.371729
  constraint.friction-: -0.333977
  constraint.torso: 3.57703e-06
  constraint.reach: -5.073e-06
  constraint.clearance: -1.08963e-08
  constraint.corner_current_back: -4.78299
  constraint.corner_target_near: -2.27577
  constraint.clearance_mid: -5.02134
  constraint.swing_descent: -26.147
  constraint.impact_friction+: -0.225936
  constraint.impact_friction-: -0.740412
  constraint.liftoff: -0.265746
  constraint.speed_min: 6.24467e-06
