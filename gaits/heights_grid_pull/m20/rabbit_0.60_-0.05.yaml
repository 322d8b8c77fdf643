format: rcbf-gait-1
model:
  file: models/rabbit.yaml
  load_mass: 20
  load_position: 0.23999999999999999
  rotor_inertia: false
  femur_length: 0.40000000000000002
  tibia_length: 0.40000000000000002
phase:
  theta_plus: -0.3027108832902819
  theta_minus: 0.46893094402054736
bezier:
  degree: 5
  coefficients:
    q31: [-0.26592321756832393, -0.28077512704430774, 0.09298591101972338, 0.034992677498084657, 0.33037675696559515, 0.50324235904415959]
    q32: [0.50324235904415959, 0.40677992464743418, 0.037879142111910014, -1.467498532393702, -0.43107207295923233, -0.26592321756832393]
    q41: [0.01799489944459845, 0.1046362586925878, 0, 0, 0, 0.022947400841289857]
    q42: [0.022947400841289857, 0.20539929051500963, 0.83592520763663314, 1.8, 3.9926591452390804e-14, 0.01799489944459845]
properties:
  dtheta_plus: 0.91985441660618261
  step_length: 0.59999999999999987
  step_height: -0.050000000000000003
  step_duration: 1.4371863912738023
  speed: 0.41748238338675742
  max_abs_torque: 44.119134862458118
  min_normal_force_mg: 1.1525352689675621
  max_friction_ratio: 0.43904144457530486
  swing_clearance_mid: 0.069559788759530949
  cost_of_transport: 0.18403649206771999
  torque_cost: 880.26354538450641
  zero_dynamics_eigenvalue: 0.51081057540176045
  impact_friction_ratio: 0.28684847990823059
  liftoff_velocity: 0.48196234075721356
provenance:
  command: rcbf gait library --clearance-floor 0.06 --descent-rate 0.1 --speed-min 0.3 --friction 0.5 --torso-max 0.6 --reach-r1 0.5 --touchdown-forward 0 --contact-pull-mass 200 --step-first 0.3 --step-spacing 0.05 --step-count 8 --max-seconds 60 --height-min -0.2 --height-max 0.2 --height-spacing 0.05 --out gaits/heights_grid_pull --loads 0,5,10,15,20 (load 20 kg) (step 0.6 m, height -0.05 m, degree 5, started from rabbit_0.60.yaml)
  rcbf_version: 0.1.0
  git: 36f80cc-dirty
  date: 2026-12-22T13:44:18Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 880.261
  max_constraint_violation: 3.77091e-06
  feasible: true
  evaluations: 907
  seconds: 0.142107
  nlopt_status: 3
  settings.step_length: 0.6
  settings.step_height: -0.05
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
  constraint.periodicity: -2.31916e-06
  constraint.eigenvalue: -0.389189
  constraint.phase_velocity: -0.122613
  constraint.torque_q31: -0.913488
  constraint.torque_q32: -0.954579
  constraint.torque_q41: -0.978246
  constraint.torque_q42: -0.988374
  constraint.normal_force: -0.955142
  constraint.friction+: -0.0767544
  constraint.friction-: -0.472204
  constraint.torso: -0.923691
  constraint.contact_pull: 3.77091e-06
  constraint.reach: -0.4
  constraint.clearance: -3.19846e-06
  constraint.corner_previous_front: -0.0244316
  constraint.corner_current_front: -0.985385
  constraint.clearance_mid: -0.391196
  constraint.swing_descent: -4.84457
  constraint.touchdown_forward: -1.29327e-07
  constraint.impact_friction+: -0.756347
  constraint.impact_friction-: -0.204889
  constraint.liftoff: -0.290282
  constraint.speed_min: -0.391643
