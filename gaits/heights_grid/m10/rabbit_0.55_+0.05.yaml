format: rcbf-gait-1
model:
  file: models/rabbit.yaml
  load_mass: 10
  load_position: 0.23999999999999999
  rotor_inertia: false
  femur_length: 0.40000000000000002
  tibia_length: 0.40000000000000002
phase:
  theta_plus: -0.39383217070979554
  theta_minus: 0.32567738286161163
bezier:
  degree: 5
  coefficients:
    q31: [-1.0992295203389268, -1.4042649549332786, -0.60494271337161831, 0.51332655587745291, -0.1532411091451843, -0.11132639340997513]
    q32: [-0.11132639340997513, -0.34591357677410384, -0.2980710539892753, -0.69525941236179822, -1.5, -1.0992295203389268]
    q41: [0.58141850650775917, 0.88557206935333299, 1.7220481361409148e-16, 1.1614515772750968e-20, 2.0486000049113611e-19, 0.044631359792670126]
    q42: [0.044631359792670126, 0.19583174848425502, 1.8, 1.7999999999999994, 1.5811981435337139, 0.58141850650775917]
properties:
  dtheta_plus: 0.79822305334770494
  step_length: 0.55000000000000004
  step_height: 0.050000000000000003
  step_duration: 1.299454888253696
  speed: 0.4232544007273164
  max_abs_torque: 61.330487736678485
  min_normal_force_mg: 0.78737122210013821
  max_friction_ratio: 0.49999993132358206
  swing_clearance_mid: 0.21309113342997207
  cost_of_transport: 0.30144395157401915
  torque_cost: 2123.8786667962072
  zero_dynamics_eigenvalue: 0.48332875235875078
  impact_friction_ratio: 0.30668071329690239
  liftoff_velocity: 0.25893151165025718
provenance:
  command: rcbf gait library --clearance-floor 0.06 --descent-rate 0.1 --speed-min 0.3 --friction 0.5 --torso-max 0.6 --reach-r1 0.5 --step-first 0.3 --step-spacing 0.05 --step-count 8 --max-seconds 60 --height-min -0.2 --height-max 0.2 --height-spacing 0.05 --out gaits/heights_grid --loads 0,5,10,15,20 (load 10 kg) (step 0.55 m, height 0.05 m, degree 5, started from rabbit_0.55.yaml)
  rcbf_version: 0.1.0
  git: 1323ce1-dirty
  date: 2026-12-22T11:14:03Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 2123.87
  max_constraint_violation: 2.79695e-06
  feasible: true
  evaluations: 683
  seconds: 0.108004
  nlopt_status: 3
  settings.step_length: 0.55
  settings.step_height: 0.05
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
  constraint.periodicity: -2.79695e-06
  constraint.eigenvalue: -0.416671
  constraint.phase_velocity: -1.61001
  constraint.torque_q31: -0.832823
  constraint.torque_q32: -0.968355
  constraint.torque_q41: -0.928171
  constraint.torque_q42: -0.991537
  constraint.normal_force: -0.58737
  constraint.friction+: 4.06992e-07
  constraint.friction-: -0.326708
  constraint.torso: -0.133732
  constraint.reach: -0.4
  constraint.clearance: -1.2565e-08
  constraint.corner_current_back: -3.94038
  constraint.corner_target_near: -2.42845e-08
  constraint.clearance_mid: -3.26182
  constraint.swing_descent: -8.54358
  constraint.impact_friction+: -0.771227
  constraint.impact_friction-: -0.184823
  constraint.liftoff: -0.201733
  constraint.speed_min: -0.410882
