format: rcbf-gait-1
model:
  file: models/rabbit.yaml
  load_mass: 15
  load_position: 0.23999999999999999
  rotor_inertia: false
  femur_length: 0.40000000000000002
  tibia_length: 0.40000000000000002
phase:
  theta_plus: -0.45816398911219491
  theta_minus: 0.39962618635880542
bezier:
  degree: 5
  coefficients:
    q31: [-1.1949202903616698, -1.9088809632444479, -0.36985699016364509, 0.34518684487755125, -0.059698089840359521, -0.055786938131317021]
    q32: [-0.055786938131317021, -0.44771285988811504, 0.2197091987030409, -1.4508563439253797, -1.5, -1.1949202903616698]
    q41: [0.58599409679427161, 1.3302528794053741, 2.5808035111654463e-21, 6.4917134473161612e-21, 3.3789282466496913e-17, 0.023307743275566804]
    q42: [0.023307743275566804, 0.17266828876891036, 1.7965809400620085, 1.218833971965638, 1.0648871916609228, 0.58599409679427161]
properties:
  dtheta_plus: 0.76297282365284957
  step_length: 0.6499999999999998
  step_height: 0.050000000000000003
  step_duration: 1.3542558874470383
  speed: 0.47996837674845977
  max_abs_torque: 92.137728389621032
  min_normal_force_mg: 0.94427257001265907
  max_friction_ratio: 0.49999999447062882
  swing_clearance_mid: 0.1254351351186529
  cost_of_transport: 0.4503663721138968
  torque_cost: 4202.890569905574
  zero_dynamics_eigenvalue: 0.41278270826396457
  impact_friction_ratio: 0.16751214472218423
  liftoff_velocity: 0.18985741041503845
provenance:
  command: rcbf gait library --clearance-floor 0.06 --descent-rate 0.1 --speed-min 0.3 --friction 0.5 --torso-max 0.6 --reach-r1 0.5 --touchdown-forward 0 --contact-pull-mass 200 --step-first 0.3 --step-spacing 0.05 --step-count 8 --max-seconds 60 --height-min -0.2 --height-max 0.2 --height-spacing 0.05 --out gaits/heights_grid_pull --loads 0,5,10,15,20 (load 15 kg) (step 0.65 m, height 0.05 m, degree 5, started from rabbit_0.65.yaml)
  rcbf_version: 0.1.0
  git: 36f80cc-dirty
  date: 2026-12-22T13:43:05Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 4202.88
  max_constraint_violation: 8.19126e-06
  feasible: true
  evaluations: 3638
  seconds: 0.888387
  nlopt_status: 3
  settings.step_length: 0.65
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
  constraint.periodicity: -3.10052e-06
  constraint.eigenvalue: -0.487217
  constraint.phase_velocity: -1.89434
  constraint.torque_q31: -0.623804
  constraint.torque_q32: -0.972256
  constraint.torque_q41: -0.897522
  constraint.torque_q42: -0.994229
  constraint.normal_force: -0.744272
  constraint.friction+: 2.99804e-07
  constraint.friction-: -0.294285
  constraint.torso: 4.79763e-11
  constraint.contact_pull: 8.19126e-06
  constraint.reach: -0.381327
  constraint.clearance: -2.40641e-12
  constraint.corner_current_back: -2.14923
  constraint.corner_target_near: -1.81868
  constraint.clearance_mid: -1.5087
  constraint.swing_descent: -9.38681
  constraint.touchdown_forward: -0.0807934
  constraint.impact_friction+: -0.658339
  constraint.impact_friction-: -0.327919
  constraint.liftoff: -0.136154
  constraint.speed_min: -0.599936
