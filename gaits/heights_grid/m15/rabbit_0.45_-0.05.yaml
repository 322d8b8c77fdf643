format: rcbf-gait-1
model:
  file: models/rabbit.yaml
  load_mass: 15
  load_position: 0.23999999999999999
  rotor_inertia: false
  femur_length: 0.40000000000000002
  tibia_length: 0.40000000000000002
phase:
  theta_plus: -0.18892959391550329
  theta_minus: 0.38839587597280401
bezier:
  degree: 5
  coefficients:
    q31: [-0.20856722813087128, 0.028896053346592954, 0.087968675548788358, 0.061357975841359366, 0.26279824675047331, 0.30731604197594836]
    q32: [0.30731604197594836, 0.20399785638845083, -0.25555861836005433, -0.88937327157358081, -0.57276206160741017, -0.20856722813087128]
    q41: [0.14890987043432469, -0.057126689885068499, 0, 2.5449634295847488e-17, 0.0099967303497684665, 0.27179426999730005]
    q42: [0.27179426999730005, 0.70071336606747514, 1.8, 1.8, 1.0925020053669379, 0.14890987043432469]
properties:
  dtheta_plus: 1.0817316950270885
  step_length: 0.45000000000000001
  step_height: -0.050000000000000003
  step_duration: 0.63882279394981623
  speed: 0.70442070048513405
  max_abs_torque: 15.439298914024139
  min_normal_force_mg: 0.30243966578182396
  max_friction_ratio: 0.50002646754720448
  swing_clearance_mid: 0.21572073790022014
  cost_of_transport: 0.14084944760493229
  torque_cost: 71.20657110257639
  zero_dynamics_eigenvalue: 0.49811521473884285
  impact_friction_ratio: 0.29669213308351727
  liftoff_velocity: 0.67919797506978363
provenance:
  command: rcbf gait library --clearance-floor 0.06 --descent-rate 0.1 --speed-min 0.3 --friction 0.5 --torso-max 0.6 --reach-r1 0.5 --step-first 0.35 --step-spacing 0.05 --step-count 7 --max-seconds 60 --height-min -0.2 --height-max 0.2 --height-spacing 0.05 --out gaits/heights_grid/m15 --fallback gaits/heights_grid/m10 (step 0.45 m, height -0.05 m, degree 5, started from rabbit_0.45.yaml)
  rcbf_version: 0.1.0
  git: 62c4aaf-dirty
  date: 2026-12-22T10:58:29Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 71.2066
  max_constraint_violation: 7.9408e-06
  feasible: true
  evaluations: 834
  seconds: 0.139808
  nlopt_status: 3
  settings.step_length: 0.45
  settings.step_height: -0.05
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
  constraint.periodicity: 4.8702e-07
  constraint.eigenvalue: -0.401885
  constraint.phase_velocity: -9.81186
  constraint.torque_q31: -0.997094
  constraint.torque_q32: -0.997949
  constraint.torque_q41: -0.999235
  constraint.torque_q42: -0.989406
  constraint.normal_force: -0.10244
  constraint.friction+: 7.9408e-06
  constraint.friction-: -0.302448
  constraint.torso: -0.901417
  constraint.reach: -0.4
  constraint.clearance: 8.32922e-07
  constraint.corner_previous_front: -0.486868
  constraint.corner_current_front: -3.16283
  constraint.clearance_mid: -3.31441
  constraint.swing_descent: -3.35299
  constraint.impact_friction+: -0.763785
  constraint.impact_friction-: -0.19491
  constraint.liftoff: -0.382004
  constraint.speed_min: -1.34807
