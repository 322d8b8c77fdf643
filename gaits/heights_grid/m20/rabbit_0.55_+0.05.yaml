format: rcbf-gait-1
model:
  file: models/rabbit.yaml
  load_mass: 20
  load_position: 0.23999999999999999
  rotor_inertia: false
  femur_length: 0.40000000000000002
  tibia_length: 0.40000000000000002
phase:
  theta_plus: -0.40839916617220529
  theta_minus: 0.30701490354099459
bezier:
  degree: 5
  coefficients:
    q31: [-1.0920313002652915, -1.3578767632886264, -0.50045483109215638, 0.4144204246309795, -0.27321738163230169, -0.15379044534130981]
    q32: [-0.15379044534130981, -0.30159032862928992, 0.022966746767504903, -0.48820626082563623, -1.5, -1.0920313002652915]
    q41: [0.48846568126371442, 0.88094196780585077, 9.0608443193080167e-16, 8.5109870540112113e-20, 4.9805825967381289e-16, 0.042812110842150718]
    q42: [0.042812110842150718, 0.19621824537051114, 1.8, 1.2935947737090263, 1.2472744258974853, 0.48846568126371442]
properties:
  dtheta_plus: 0.83760580255349515
  step_length: 0.55000000000000004
  step_height: 0.050000000000000003
  step_duration: 1.3607965357007408
  speed: 0.40417504422641559
  max_abs_torque: 79.563272738681007
  min_normal_force_mg: 0.99128899233145584
  max_friction_ratio: 0.50000004432275336
  swing_clearance_mid: 0.17418087591590223
  cost_of_transport: 0.35394899446580386
  torque_cost: 3232.1901661487523
  zero_dynamics_eigenvalue: 0.52451194160007808
  impact_friction_ratio: 0.30537603226228166
  liftoff_velocity: 0.26195114011787074
provenance:
  command: rcbf gait library --clearance-floor 0.06 --descent-rate 0.1 --speed-min 0.3 --friction 0.5 --torso-max 0.6 --reach-r1 0.5 --step-first 0.35 --step-spacing 0.05 --step-count 7 --max-seconds 60 --height-min -0.2 --height-max 0.2 --height-spacing 0.05 --out gaits/heights_grid/m20 --fallback gaits/heights_grid/m15 (step 0.55 m, height 0.05 m, degree 5, started from rabbit_0.55.yaml)
  rcbf_version: 0.1.0
  git: 62c4aaf-dirty
  date: 2026-12-22T10:59:10Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 3232.18
  max_constraint_violation: 2.2158e-06
  feasible: true
  evaluations: 478
  seconds: 0.0757923
  nlopt_status: 3
  settings.step_length: 0.55
  settings.step_height: 0.05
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
  constraint.periodicity: -2.2158e-06
  constraint.eigenvalue: -0.375488
  constraint.phase_velocity: -0.763026
  constraint.torque_q31: -0.719157
  constraint.torque_q32: -0.84236
  constraint.torque_q41: -0.928782
  constraint.torque_q42: -0.984648
  constraint.normal_force: -0.791288
  constraint.friction+: 5.91532e-07
  constraint.friction-: -0.35417
  constraint.torso: -0.168705
  constraint.reach: -0.4
  constraint.clearance: -1.72943e-08
  constraint.corner_current_back: -2.57814
  constraint.corner_target_near: -2.81864e-08
  constraint.clearance_mid: -2.48362
  constraint.swing_descent: -6.81322
  constraint.impact_friction+: -0.770261
  constraint.impact_friction-: -0.186138
  constraint.liftoff: -0.188496
  constraint.speed_min: -0.347279
