format: rcbf-gait-1
model:
  file: models/rabbit.yaml
  load_mass: 20
  load_position: 0.23999999999999999
  rotor_inertia: false
  femur_length: 0.40000000000000002
  tibia_length: 0.40000000000000002
phase:
  theta_plus: -0.27307582708959693
  theta_minus: 0.18202004023717477
bezier:
  degree: 5
  coefficients:
    q31: [-0.79916321980297778, -0.85692659440753394, -0.34156595924380684, 0.2553952609267261, -0.087286143480975104, -0.11671985195911436]
    q32: [-0.11671985195911436, -0.39457982089118915, -0.17309345662512515, -1.4999999999999996, -1.5, -0.79916321980297778]
    q41: [0.61457373615390065, 0.49482720002269009, 4.7802217028023754e-16, 0, 2.9491993157500229e-16, 0.15987873511971729]
    q42: [0.15987873511971729, 0.44213916014543475, 1.8, 1.2948086282922004, 1.7999999999999992, 0.61457373615390065]
properties:
  dtheta_plus: 0.51064925134521855
  step_length: 0.34999999999999998
  step_height: 0.050000000000000003
  step_duration: 1.1665783349333869
  speed: 0.30002271559413574
  max_abs_torque: 58.015823924422641
  min_normal_force_mg: 1.1792573512545927
  max_friction_ratio: 0.22395154254063912
  swing_clearance_mid: 0.17302650086628391
  cost_of_transport: 0.4978940747348814
  torque_cost: 3233.8919084595846
  zero_dynamics_eigenvalue: 0.6226761853426378
  impact_friction_ratio: 0.0051726135604971257
  liftoff_velocity: 0.29128237353330511
provenance:
  command: rcbf gait library --clearance-floor 0.06 --descent-rate 0.1 --speed-min 0.3 --friction 0.5 --torso-max 0.6 --reach-r1 0.5 --touchdown-forward 0 --contact-pull-mass 200 --step-first 0.3 --step-spacing 0.05 --step-count 8 --max-seconds 60 --height-min -0.2 --height-max 0.2 --height-spacing 0.05 --out gaits/heights_grid_pull --loads 0,5,10,15,20 (load 20 kg) (step 0.35 m, height 0.05 m, degree 5, started from rabbit_0.35.yaml)
  rcbf_version: 0.1.0
  git: 36f80cc-dirty
  date: 2026-12-22T13:43:59Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 3233.86
  max_constraint_violation: 9.88639e-06
  feasible: true
  evaluations: 1395
  seconds: 0.33402
  nlopt_status: 3
  settings.step_length: 0.35
  settings.step_height: 0.05
  settings.stone_width: 0.05
  settings.corner_clearance: 0.02
  settings.speed: free
  settings.reach_R1: 0.5
  settings.speed_min: 0.3
  settings.contact_pull_mass: 200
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
  constraint.periodicity: 9.88639e-06
  constraint.eigenvalue: -0.277324
  constraint.phase_velocity: -0.722847
  constraint.torque_q31: -0.85042
  constraint.torque_q32: -0.96198
  constraint.torque_q41: -0.864977
  constraint.torque_q42: -0.974167
  constraint.normal_force: -0.979262
  constraint.friction+: -0.325535
  constraint.friction-: -0.520184
  constraint.torso: -0.511825
  constraint.contact_pull: -0.617961
  constraint.reach: -0.0465706
  constraint.clearance: 9.20325e-07
  constraint.corner_current_back: -2.90911
  constraint.corner_target_near: -3.2117
  constraint.clearance_mid: -2.46053
  constraint.swing_descent: -19.5273
  constraint.touchdown_forward: 5.73554e-08
  constraint.impact_friction+: -0.505166
  constraint.impact_friction-: -0.494821
  constraint.liftoff: -0.363083
  constraint.speed_min: 7.66771e-06
