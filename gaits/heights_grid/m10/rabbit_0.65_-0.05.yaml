format: rcbf-gait-1
model:
  file: models/rabbit.yaml
  load_mass: 10
  load_position: 0.23999999999999999
  rotor_inertia: false
  femur_length: 0.40000000000000002
  tibia_length: 0.40000000000000002
phase:
  theta_plus: -0.3393266652723716
  theta_minus: 0.50180727438097128
bezier:
  degree: 5
  coefficients:
    q31: [-0.6451702163281704, -0.72875796671579163, -0.014759499973365177, 0.011943560400810562, 0.063653126636445512, 0.27648298500640667]
    q32: [0.27648298500640667, 0.055158889302398484, 0.7399540744851355, -0.89673461730032145, -1.0272806783124464, -0.6451702163281704]
    q41: [0.17966607564541992, 0.24116961455119754, 2.8374200834700171e-17, 0, 2.1426124034853522e-15, 0.018627552282951553]
    q42: [0.018627552282951553, 0.27683088986157778, 0.13681823395957646, 1.8, 1.2046330134597658, 0.17966607564541992]
properties:
  dtheta_plus: 0.9364312393544818
  step_length: 0.65000000000000002
  step_height: -0.050000000000000003
  step_duration: 1.0945500148007588
  speed: 0.59385134640770132
  max_abs_torque: 33.962702669854181
  min_normal_force_mg: 0.50710779071447398
  max_friction_ratio: 0.50000000304293424
  swing_clearance_mid: 0.12052637354645457
  cost_of_transport: 0.14282019055979506
  torque_cost: 457.35349347226673
  zero_dynamics_eigenvalue: 0.41861627793388534
  impact_friction_ratio: 0.45328424868980349
  liftoff_velocity: 0.51742645671061149
provenance:
  command: rcbf gait library --clearance-floor 0.06 --descent-rate 0.1 --speed-min 0.3 --friction 0.5 --torso-max 0.6 --reach-r1 0.5 --step-first 0.3 --step-spacing 0.05 --step-count 8 --max-seconds 60 --height-min -0.2 --height-max 0.2 --height-spacing 0.05 --out gaits/heights_grid --loads 0,5,10,15,20 (load 10 kg) (step 0.65 m, height -0.05 m, degree 5, started from rabbit_0.65.yaml)
  rcbf_version: 0.1.0
  git: 1323ce1-dirty
  date: 2026-12-22T11:14:09Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 457.352
  max_constraint_violation: 2.49056e-06
  feasible: true
  evaluations: 1074
  seconds: 0.172482
  nlopt_status: 3
  settings.step_length: 0.65
  settings.step_height: -0.05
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
  constraint.periodicity: -2.49056e-06
  constraint.eigenvalue: -0.481384
  constraint.phase_velocity: -4.1461
  constraint.torque_q31: -0.948786
  constraint.torque_q32: -0.981477
  constraint.torque_q41: -0.998123
  constraint.torque_q42: -0.994866
  constraint.normal_force: -0.307107
  constraint.friction+: -7.31496e-08
  constraint.friction-: -0.362675
  constraint.torso: -0.542111
  constraint.reach: -0.4
  constraint.clearance: -4.18071e-10
  constraint.corner_previous_front: -0.587286
  constraint.corner_current_front: -1.60737
  constraint.clearance_mid: -1.41053
  constraint.swing_descent: -2.00794
  constraint.impact_friction+: -0.86825
  constraint.impact_friction-: -0.0425486
  constraint.liftoff: -0.253256
  constraint.speed_min: -0.979522
