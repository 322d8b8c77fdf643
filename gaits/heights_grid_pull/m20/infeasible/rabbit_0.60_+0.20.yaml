format: rcbf-gait-1
model:
  file: models/rabbit.yaml
  load_mass: 20
  load_position: 0.23999999999999999
  rotor_inertia: false
  femur_length: 0.40000000000000002
  tibia_length: 0.40000000000000002
phase:
  theta_plus: -0.61455505696755863
  theta_minus: 0.24456412232382405
bezier:
  degree: 5
  coefficients:
    q31: [-1.4301918859524168, -2.4978295410412636, -0.42710828459962408, -0.27271753919705627, 0.30014349416849861, -0.10847936148036486]
    q32: [-0.10847936148036486, -0.9214307361349553, 1.2519539926731817, -1.5, -1.4999999973151406, -1.4301918859524168]
    q41: [0.98567094555354851, 1.5648188710327926, 0, 0.12974882037608354, 0, 0.060484255192210165]
    q42: [0.060484255192210165, 0.1983219870437144, 1.8, 1.8, 1.5495869094913008, 0.98567094555354851]
properties:
  dtheta_plus: 0
  step_length: 0.60000000000000042
  step_height: 0.20000000000000001
  step_duration: 859119.17929137836
  speed: 6.9838971642432023e-07
  max_abs_torque: 83.761870403115637
  min_normal_force_mg: 0.99431145532786114
  max_friction_ratio: 0.40022378081055282
  swing_clearance_mid: 0.24019824606317738
  cost_of_transport: 0.63244262107190841
  torque_cost: 3588104820.2499151
  zero_dynamics_eigenvalue: 0.38953422661813591
  impact_friction_ratio: 0.11642283021498044
  liftoff_velocity: 0
provenance:
  command: rcbf gait library --clearance-floor 0.06 --descent-rate 0.1 --speed-min 0.3 --friction 0.5 --torso-max 0.6 --reach-r1 0.5 --touchdown-forward 0 --contact-pull-mass 200 --step-first 0.3 --step-spacing 0.05 --step-count 8 --max-seconds 60 --height-min -0.2 --height-max 0.2 --height-spacing 0.05 --out gaits/heights_grid_pull --loads 0,5,10,15,20 (load 20 kg) (step 0.6 m, height 0.2 m, degree 5, started from rabbit_0.60_+0.10.yaml)
  rcbf_version: 0.1.0
  git: 36f80cc-dirty
  date: 2026-12-22T13:44:18Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 6.79529e+08
  max_constraint_violation: 14.7244
  feasible: false
  evaluations: 1136
  seconds: 0.24477
  nlopt_status: "stopped: nlopt roundoff-limited"
  settings.step_length: 0.6
  settings.step_height: 0.2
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
  constraint.periodicity: -0.746384
  constraint.eigenvalue: -0.510466
  constraint.phase_velocity: 14.7244
  constraint.torque_q31: 0.0987658
  constraint.torque_q32: -0.839086
  constraint.torque_q41: -0.266749
  constraint.torque_q42: -0.975474
  constraint.normal_force: -0.716339
  constraint.friction+: -0.420187
  constraint.friction-: 0.0807426
  constraint.torso: 0.113599
  constraint.contact_pull: -0.117636
  constraint.reach: -0.4
  constraint.clearance: 0.213766
  constraint.corner_current_back: -4.05621
  constraint.corner_target_near: -0.871404
  constraint.clearance_mid: -3.80396
  constraint.swing_descent: -14.0475
  constraint.touchdown_forward: 1.8078e-05
  constraint.impact_friction+: -0.612287
  constraint.impact_friction-: -0.381004
  constraint.liftoff: -0.083485
  constraint.speed_min: 0.999995
