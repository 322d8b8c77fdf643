format: rcbf-gait-1
model:
  file: models/rabbit.yaml
  load_mass: 10
  load_position: 0.23999999999999999
  rotor_inertia: false
  femur_length: 0.40000000000000002
  tibia_length: 0.40000000000000002
phase:
  theta_plus: -0.25752977029704105
  theta_minus: 0.54434729359283485
bezier:
  degree: 5
  coefficients:
    q31: [-0.1443461911428616, -0.62142402027793631, 0.41777145925742887, 0.62455123078396435, 0.2327770401046807, 0.13203268762353351]
    q32: [0.13203268762353351, -0.53655353132316363, -0.48578075919392583, -0.32216330010043376, -0.28596910446106305, -0.1443461911428616]
    q41: [0.10890143885660097, -0.14520389347287627, 8.535630077487491e-07, 0.50392040525586768, 0.973296250740044, 1.1598978091035625]
    q42: [1.1598978091035625, 1.2574339245070287, 1.8, 0.96714592515650744, 0.5386627808302149, 0.10890143885660097]
properties:
  dtheta_plus: 0.4790102189112006
  step_length: 0.55000000000000004
  step_height: -0.20000000000000001
  step_duration: 1.6114373503899344
  speed: 0.34131019730113088
  max_abs_torque: 85.658064810622832
  min_normal_force_mg: 0.97819931310329933
  max_friction_ratio: 0.42410270626789498
  swing_clearance_mid: 0.11941064496422577
  cost_of_transport: 0.47966722585438393
  torque_cost: 4758.10583010763
  zero_dynamics_eigenvalue: 0.4236815679968533
  impact_friction_ratio: 0.20085284012110544
  liftoff_velocity: 0.31782131692764692
provenance:
  command: rcbf gait library --clearance-floor 0.06 --descent-rate 0.1 --speed-min 0.3 --friction 0.5 --torso-max 0.6 --reach-r1 0.5 --touchdown-forward 0 --contact-pull-mass 200 --step-first 0.3 --step-spacing 0.05 --step-count 8 --max-seconds 60 --height-min -0.2 --height-max 0.2 --height-spacing 0.05 --out gaits/heights_grid_pull --loads 0,5,10,15,20 (load 10 kg) (step 0.55 m, height -0.2 m, degree 5, started from rabbit_0.55_-0.15.yaml)
  rcbf_version: 0.1.0
  git: 36f80cc-dirty
  date: 2026-12-22T13:41:22Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 4758.1
  max_constraint_violation: 3.05826e-06
  feasible: true
  evaluations: 1768
  seconds: 0.452246
  nlopt_status: 3
  settings.step_length: 0.55
  settings.step_height: -0.2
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
  constraint.periodicity: -2.39277e-06
  constraint.eigenvalue: -0.476318
  constraint.phase_velocity: -0.000330804
  constraint.torque_q31: -0.8556
  constraint.torque_q32: -0.989396
  constraint.torque_q41: -0.676068
  constraint.torque_q42: -0.997899
  constraint.normal_force: -0.778199
  constraint.friction+: -0.0750529
  constraint.friction-: -0.428922
  constraint.torso: -0.362732
  constraint.contact_pull: 3.05826e-06
  constraint.reach: -0.395347
  constraint.clearance: 3.32576e-09
  constraint.corner_previous_front: 8.98787e-08
  constraint.corner_current_front: -2.6753
  constraint.clearance_mid: -1.38821
  constraint.swing_descent: -6.41096
  constraint.touchdown_forward: -0.0021216
  constraint.impact_friction+: -0.68713
  constraint.impact_friction-: -0.29329
  constraint.liftoff: -0.18076
  constraint.speed_min: -0.137758
