format: rcbf-gait-1
model:
  file: models/rabbit.yaml
  load_mass: 5
  load_position: 0.23999999999999999
  rotor_inertia: false
  femur_length: 0.40000000000000002
  tibia_length: 0.40000000000000002
phase:
  theta_plus: -0.31887267601983926
  theta_minus: 0.22933154716516549
bezier:
  degree: 5
  coefficients:
    q31: [-1.1403442242416468, -1.6905836902826645, -0.87131725678499972, 0.49295967817761366, 0.13927828829936689, -0.26282031563680652]
    q32: [-0.26282031563680652, -0.93441554216880329, 0.62956767321354956, -1.4320666071435082, -1.4999970000014999, -1.1403442242416468]
    q41: [0.99086428207480914, 1.2055758612022709, 0, 1.4558378780933287e-20, 2.0141278815404787e-17, 0.33222491123513775]
    q42: [0.33222491123513775, 0.78899875826694765, 1.8, 1.7667471323718411, 1.8, 0.99086428207480914]
properties:
  dtheta_plus: 0.45804544191648844
  step_length: 0.40000000000000002
  step_height: 0.10000000000000001
  step_duration: 1.3333303489785624
  speed: 0.30000067148132642
  max_abs_torque: 97.805508198430644
  min_normal_force_mg: 0.73306862105230564
  max_friction_ratio: 0.34809160885500656
  swing_clearance_mid: 0.25982703335453661
  cost_of_transport: 0.67950485909818259
  torque_cost: 5860.7982195108352
  zero_dynamics_eigenvalue: 0.46859720400820709
  impact_friction_ratio: 0.18014371523116765
  liftoff_velocity: 0.14390391388022247
provenance:
  command: rcbf gait library --clearance-floor 0.06 --descent-rate 0.1 --speed-min 0.3 --friction 0.5 --torso-max 0.6 --reach-r1 0.5 --step-first 0.3 --step-spacing 0.05 --step-count 8 --max-seconds 60 --height-min -0.2 --height-max 0.2 --height-spacing 0.05 --out gaits/heights_grid --loads 0,5,10,15,20 (load 5 kg) (step 0.4 m, height 0.1 m, degree 5, started from rabbit_0.40_+0.05.yaml)
  rcbf_version: 0.1.0
  git: 1323ce1-dirty
  date: 2026-12-22T11:14:18Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 5860.8
  max_constraint_violation: 1.31591e-06
  feasible: true
  evaluations: 3539
  seconds: 0.567237
  nlopt_status: 3
  settings.step_length: 0.4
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
  constraint.periodicity: 2.0368e-07
  constraint.eigenvalue: -0.431403
  constraint.phase_velocity: -1.07077
  constraint.torque_q31: -0.883425
  constraint.torque_q32: -0.846209
  constraint.torque_q41: -0.574848
  constraint.torque_q42: -0.977378
  constraint.normal_force: -0.533069
  constraint.friction+: -0.285608
  constraint.friction-: -0.229541
  constraint.torso: -1.54427e-07
  constraint.reach: -1.0511e-05
  constraint.clearance: 3.9522e-07
  constraint.corner_current_back: -4.60963
  constraint.corner_target_near: -2.79811
  constraint.clearance_mid: -4.19654
  constraint.swing_descent: -22.1232
  constraint.impact_friction+: -0.314789
  constraint.impact_friction-: -0.669369
  constraint.liftoff: -0.223533
  constraint.speed_min: 1.31591e-06
