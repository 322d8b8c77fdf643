format: rcbf-gait-1
model:
  file: models/rabbit.yaml
  load_mass: 5
  load_position: 0.23999999999999999
  rotor_inertia: false
  femur_length: 0.40000000000000002
  tibia_length: 0.40000000000000002
phase:
  theta_plus: -0.47928603485724486
  theta_minus: 0.057858390073111096
bezier:
  degree: 5
  coefficients:
    q31: [-1.1998398972024469, -1.8517932293832762, -0.056319828268154376, 0.12605348169880953, 0.3547185584696424, -0.24189457071588688]
    q32: [-0.24189457071588688, -0.99487522163598618, 1.4999999999986529, -0.94585055435260545, -1.4999999999993348, -1.1998398972024469]
    q41: [1.2000012, 1.4078045226568559, 0, 0, 0, 0.35839939688759181]
    q42: [0.35839939688759181, 0.76584891951360956, 1.8, 1.8, 1.8, 1.2000012]
properties:
  dtheta_plus: 0
  step_length: 0.34999999999999992
  step_height: 0.20000000000000001
  step_duration: 537144.42493035481
  speed: 6.5159384283915876e-07
  max_abs_torque: 82.133720296186851
  min_normal_force_mg: 0.22822836256981238
  max_friction_ratio: 0.80001714067324714
  swing_clearance_mid: 0.26388634540781458
  cost_of_transport: 1.3609216985935515
  torque_cost: 4850198133.0062494
  zero_dynamics_eigenvalue: 0.4767919809032648
  impact_friction_ratio: 0.22934293640921319
  liftoff_velocity: 0
provenance:
  command: rcbf gait library --clearance-floor 0.06 --descent-rate 0.1 --speed-min 0.3 --friction 0.5 --torso-max 0.6 --reach-r1 0.5 --step-first 0.3 --step-spacing 0.05 --step-count 8 --max-seconds 60 --height-min -0.2 --height-max 0.2 --height-spacing 0.05 --out gaits/heights_grid --loads 0,5,10,15,20 (load 5 kg) (step 0.35 m, height 0.2 m, degree 5, started from rabbit_0.35_+0.10.yaml)
  rcbf_version: 0.1.0
  git: 1323ce1-dirty
  date: 2026-12-22T11:14:16Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 4.27547e+09
  max_constraint_violation: 110.845
  feasible: false
  evaluations: 479
  seconds: 0.10985
  nlopt_status: "stopped: nlopt roundoff-limited"
  settings.step_length: 0.35
  settings.step_height: 0.2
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
  constraint.periodicity: -1.64804
  constraint.eigenvalue: -0.423208
  constraint.phase_velocity: 110.845
  constraint.torque_q31: -0.700641
  constraint.torque_q32: -0.854996
  constraint.torque_q41: -0.611348
  constraint.torque_q42: -0.989079
  constraint.normal_force: -0.0282284
  constraint.friction+: -0.132378
  constraint.friction-: 0.127448
  constraint.torso: -0.468915
  constraint.reach: -0.000172591
  constraint.clearance: 0.241835
  constraint.corner_current_back: -4.84517
  constraint.corner_target_near: -1.93005
  constraint.clearance_mid: -4.27773
  constraint.swing_descent: -27.9027
  constraint.impact_friction+: -0.263808
  constraint.impact_friction-: -0.710887
  constraint.liftoff: -0.194696
  constraint.speed_min: 0.999998
