format: rcbf-gait-1
model:
  file: models/rabbit.yaml
  load_mass: 20
  load_position: 0.23999999999999999
  rotor_inertia: false
  femur_length: 0.40000000000000002
  tibia_length: 0.40000000000000002
phase:
  theta_plus: -0.50448699232060878
  theta_minus: 0.34303646139302291
bezier:
  degree: 5
  coefficients:
    q31: [-1.0950614315990876, -1.0947330410366398, -0.40718930372483725, -0.42650116472173044, -0.92844402484422572, -0.27390787093830915]
    q32: [-0.27390787093830915, 0.32488522888086124, -0.0067752342676191697, -1.497982241794886, -1.5, -1.0950614315990876]
    q41: [0.2424952763010024, 0.77017307609307795, 1.5432347375910274e-16, 0, 0.83661342275889561, 0.29523506240670871]
    q42: [0.29523506240670871, -0.43412153082873206, 1.8, 1.1573867570424399, 0.33071495557238823, 0.2424952763010024]
properties:
  dtheta_plus: 1.7476062743080849
  step_length: 0.65000000000000002
  step_height: 0.050000000000000003
  step_duration: 0.89369808765281711
  speed: 0.72731497245019427
  max_abs_torque: 139.70190439740543
  min_normal_force_mg: 1.0219855385741772
  max_friction_ratio: 0.49998758852329639
  swing_clearance_mid: 0.084660385759019741
  cost_of_transport: 0.44847913168446063
  torque_cost: 3294.8293982324672
  zero_dynamics_eigenvalue: 0.83749861470774978
  impact_friction_ratio: 0.43052296554680047
  liftoff_velocity: 0.40642954272870718
provenance:
  command: rcbf gait library --clearance-floor 0.06 --descent-rate 0.1 --speed-min 0.3 --friction 0.5 --torso-max 0.6 --reach-r1 0.5 --step-first 0.35 --step-spacing 0.05 --step-count 7 --max-seconds 60 --height-min -0.2 --height-max 0.2 --height-spacing 0.05 --out gaits/heights_grid/m20 --fallback gaits/heights_grid/m15 (step 0.65 m, height 0.05 m, degree 5, started from rabbit_0.65.yaml)
  rcbf_version: 0.1.0
  git: 62c4aaf-dirty
  date: 2026-12-22T10:59:14Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 3294.82
  max_constraint_violation: 3.87027e-06
  feasible: true
  evaluations: 715
  seconds: 0.116751
  nlopt_status: 3
  settings.step_length: 0.65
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
  constraint.periodicity: -3.87027e-06
  constraint.eigenvalue: -0.0625014
  constraint.phase_velocity: -7.12098
  constraint.torque_q31: -0.132568
  constraint.torque_q32: -0.832784
  constraint.torque_q41: -0.85941
  constraint.torque_q42: -0.906802
  constraint.normal_force: -0.821977
  constraint.friction+: -0.167844
  constraint.friction-: -8.35683e-06
  constraint.torso: -0.0967121
  constraint.reach: -0.4
  constraint.clearance: -4.71718e-07
  constraint.corner_current_back: -1.08273
  constraint.corner_target_near: -7.13727e-06
  constraint.clearance_mid: -0.693208
  constraint.swing_descent: -3.4296
  constraint.impact_friction+: -0.85468
  constraint.impact_friction-: -0.0638143
  constraint.liftoff: -0.16327
  constraint.speed_min: -1.42448
