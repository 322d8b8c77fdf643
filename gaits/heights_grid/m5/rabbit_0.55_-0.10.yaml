format: rcbf-gait-1
model:
  file: models/rabbit.yaml
  load_mass: 5
  load_position: 0.23999999999999999
  rotor_inertia: false
  femur_length: 0.40000000000000002
  tibia_length: 0.40000000000000002
phase:
  theta_plus: -0.19191101324081658
  theta_minus: 0.52736513717582945
bezier:
  degree: 5
  coefficients:
    q31: [-0.20882441416518097, 0.018641024639982157, 0.14612117099496125, 0.18020834846663664, 0.35542306562597903, 0.43113026968051527]
    q32: [0.43113026968051527, 0.3157827293127321, -0.12786500146259699, -0.7823667325686634, -0.54866064911032242, -0.20882441416518097]
    q41: [0.14948664526995731, -0.023662636334058795, 8.5986549640520299e-17, 0, 0.081135961218076008, 0.30812957841185695]
    q42: [0.30812957841185695, 0.74191772479168172, 1.7999999999999994, 1.8, 1.1427999179030397, 0.14948664526995731]
properties:
  dtheta_plus: 1.2085529581665533
  step_length: 0.55000000000000004
  step_height: -0.10000000000000001
  step_duration: 0.62679101844648288
  speed: 0.87748545179091542
  max_abs_torque: 20.433825851626189
  min_normal_force_mg: 0.20000008750329279
  max_friction_ratio: 0.50004614802159919
  swing_clearance_mid: 0.23132091373366587
  cost_of_transport: 0.13913853428681819
  torque_cost: 79.575590293133459
  zero_dynamics_eigenvalue: 0.38529855868812096
  impact_friction_ratio: 0.32139485283967345
  liftoff_velocity: 0.76916110235831081
provenance:
  command: rcbf gait library --clearance-floor 0.06 --descent-rate 0.1 --speed-min 0.3 --friction 0.5 --torso-max 0.6 --reach-r1 0.5 --step-first 0.3 --step-spacing 0.05 --step-count 8 --max-seconds 60 --height-min -0.2 --height-max 0.2 --height-spacing 0.05 --out gaits/heights_grid --loads 0,5,10,15,20 (load 5 kg) (step 0.55 m, height -0.1 m, degree 5, started from rabbit_0.55_-0.05.yaml)
  rcbf_version: 0.1.0
  git: 1323ce1-dirty
  date: 2026-12-22T11:14:24Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 79.5756
  max_constraint_violation: 9.25321e-06
  feasible: true
  evaluations: 512
  seconds: 0.0828116
  nlopt_status: 3
  settings.step_length: 0.55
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
  constraint.periodicity: 6.96784e-07
  constraint.eigenvalue: -0.514701
  constraint.phase_velocity: -16.7969
  constraint.torque_q31: -0.996778
  constraint.torque_q32: -0.997306
  constraint.torque_q41: -0.999243
  constraint.torque_q42: -0.981443
  constraint.normal_force: -3.39333e-07
  constraint.friction+: 9.25321e-06
  constraint.friction-: -0.20001
  constraint.torso: -0.903617
  constraint.reach: -0.4
  constraint.clearance: 8.0553e-07
  constraint.corner_previous_front: -0.289148
  constraint.corner_current_front: -3.38622
  constraint.clearance_mid: -3.62642
  constraint.swing_descent: -3.70153
  constraint.impact_friction+: -0.781999
  constraint.impact_friction-: -0.170039
  constraint.liftoff: -0.340828
  constraint.speed_min: -1.92495
