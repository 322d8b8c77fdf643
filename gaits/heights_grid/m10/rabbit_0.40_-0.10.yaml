format: rcbf-gait-1
model:
  file: models/rabbit.yaml
  load_mass: 10
  load_position: 0.23999999999999999
  rotor_inertia: false
  femur_length: 0.40000000000000002
  tibia_length: 0.40000000000000002
phase:
  theta_plus: -0.12949652797706215
  theta_minus: 0.40536472121741646
bezier:
  degree: 5
  coefficients:
    q31: [-0.11076694811899986, 0.08613764055229596, 0.038859430961823621, 0.21168305762491921, 0.16374887304773147, 0.14001014545713764]
    q32: [0.14001014545713764, 0.0015957860727676687, -0.53779787958792702, -0.67100001132726261, -0.37404550710424356, -0.11076694811899986]
    q41: [0.12200451222342774, -0.068100250867309961, 0, 5.1605270553231435e-17, 0.38442530072126008, 0.69017282346011011]
    q42: [0.69017282346011011, 1.118529710774012, 1.8, 1.8, 0.92584757612697632, 0.12200451222342774]
properties:
  dtheta_plus: 0.85962348299215952
  step_length: 0.40000000000000002
  step_height: -0.10000000000000001
  step_duration: 0.60594017753971896
  speed: 0.66013117272419242
  max_abs_torque: 11.872149771367972
  min_normal_force_mg: 0.19203126592674097
  max_friction_ratio: 0.29000454132889047
  swing_clearance_mid: 0.22180197953009265
  cost_of_transport: 0.17084502705566817
  torque_cost: 92.815125099047663
  zero_dynamics_eigenvalue: 0.35881845042371918
  impact_friction_ratio: 0.21205373180361267
  liftoff_velocity: 0.74657969741667096
provenance:
  command: rcbf gait library --clearance-floor 0.06 --descent-rate 0.1 --speed-min 0.3 --friction 0.5 --torso-max 0.6 --reach-r1 0.5 --step-first 0.3 --step-spacing 0.05 --step-count 8 --max-seconds 60 --height-min -0.2 --height-max 0.2 --height-spacing 0.05 --out gaits/heights_grid --loads 0,5,10,15,20 (load 10 kg) (step 0.4 m, height -0.1 m, degree 5, started from rabbit_0.40_-0.05.yaml)
  rcbf_version: 0.1.0
  git: 1323ce1-dirty
  date: 2026-12-22T11:13:59Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 92.8144
  max_constraint_violation: 7.13767e-06
  feasible: true
  evaluations: 782
  seconds: 0.126448
  nlopt_status: 3
  settings.step_length: 0.4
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
  constraint.periodicity: -7.13767e-06
  constraint.eigenvalue: -0.541182
  constraint.phase_velocity: -8.69491
  constraint.torque_q31: -0.998924
  constraint.torque_q32: -0.995779
  constraint.torque_q41: -0.993736
  constraint.torque_q42: -0.995094
  constraint.normal_force: 3.30089e-06
  constraint.friction+: -0.054816
  constraint.friction-: -0.144752
  constraint.torso: -0.867114
  constraint.reach: -0.4
  constraint.clearance: -1.10726e-07
  constraint.corner_previous_front: -0.232652
  constraint.corner_current_front: -3.18977
  constraint.clearance_mid: -3.43604
  constraint.swing_descent: -5.78992
  constraint.impact_friction+: -0.696565
  constraint.impact_friction-: -0.281683
  constraint.liftoff: -0.406968
  constraint.speed_min: -1.20045
