format: rcbf-gait-1
model:
  file: models/rabbit.yaml
  load_mass: 20
  load_position: 0.23999999999999999
  rotor_inertia: false
  femur_length: 0.40000000000000002
  tibia_length: 0.40000000000000002
phase:
  theta_plus: -0.091268746578545154
  theta_minus: 0.40556817659865319
bezier:
  degree: 5
  coefficients:
    q31: [-0.04715345765033585, 0.15331171769757415, -0.1054511385119568, 0.19627372957598155, 0.0618526828681321, 0.0036587210911785961]
    q32: [0.0036587210911785961, -0.13947197589532737, -0.9353662398576057, -0.51872177967896005, -0.30814310652545529, -0.04715345765033585]
    q41: [0.10538668911094241, -0.13492813462088971, 3.6384796557676003e-18, 0.21567024199854692, 0.67708325368689126, 0.99743617798231032]
    q42: [0.99743617798231032, 1.40171348488968, 1.8, 1.8, 0.96733810523444563, 0.10538668911094241]
properties:
  dtheta_plus: 0.65163897028623941
  step_length: 0.34999999999999998
  step_height: -0.14999999999999999
  step_duration: 0.6407518743955648
  speed: 0.5462332830944312
  max_abs_torque: 16.974041623344107
  min_normal_force_mg: 0.19949982739081998
  max_friction_ratio: 0.22783157570733006
  swing_clearance_mid: 0.22636301748084148
  cost_of_transport: 0.33399704881713177
  torque_cost: 246.56203057806957
  zero_dynamics_eigenvalue: 0.2741984003700475
  impact_friction_ratio: 0.13846071524389267
  liftoff_velocity: 0.68849972965847095
provenance:
  command: rcbf gait library --clearance-floor 0.06 --descent-rate 0.1 --speed-min 0.3 --friction 0.5 --torso-max 0.6 --step-first 0.35 --step-spacing 0.05 --step-count 7 --max-seconds 60 --height-min -0.2 --height-max 0.2 --height-spacing 0.05 --out gaits/heights_grid/m20 (step 0.35 m, height -0.15 m, degree 5, started from rabbit_0.35_-0.10.yaml)
  rcbf_version: 0.1.0
  git: 5f7d850-dirty
  date: 2026-12-22T10:33:42Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 246.562
  max_constraint_violation: 6.18353e-06
  feasible: true
  evaluations: 1020
  seconds: 0.173069
  nlopt_status: 3
  settings.step_length: 0.35
  settings.step_height: -0.15
  settings.stone_width: 0.05
  settings.corner_clearance: 0.02
  settings.speed: free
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
  constraint.periodicity: -1.36528e-06
  constraint.eigenvalue: -0.625802
  constraint.phase_velocity: -4.22981
  constraint.torque_q31: -0.996219
  constraint.torque_q32: -0.991445
  constraint.torque_q41: -0.991566
  constraint.torque_q42: -0.987195
  constraint.normal_force: 6.18353e-06
  constraint.friction+: -0.0927062
  constraint.friction-: -0.0827745
  constraint.torso: -0.838652
  constraint.clearance: -1.03532e-06
  constraint.corner_previous_front: -0.125559
  constraint.corner_current_front: -3.52367
  constraint.clearance_mid: -3.52726
  constraint.swing_descent: -7.99466
  constraint.impact_friction+: -0.632427
  constraint.impact_friction-: -0.358123
  constraint.liftoff: -0.370322
  constraint.speed_min: -0.820779
