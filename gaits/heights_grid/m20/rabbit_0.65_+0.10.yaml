format: rcbf-gait-1
model:
  file: models/rabbit.yaml
  load_mass: 20
  load_position: 0.23999999999999999
  rotor_inertia: false
  femur_length: 0.40000000000000002
  tibia_length: 0.40000000000000002
phase:
  theta_plus: -0.50651726963307386
  theta_minus: 0.37885457497778935
bezier:
  degree: 5
  coefficients:
    q31: [-1.3768618317194803, -1.6702174782457972, -1.0116102874933002, 0.25906981302917359, -0.71907292834539238, -0.16563349295099311]
    q32: [-0.16563349295099311, 0.37871406413135206, 0.53166228859201636, -1.5, -1.4999999999999996, -1.3768618317194803]
    q41: [0.82862145100134987, 1.2924627045301378, 0, 4.9235717059111211e-16, 1.2283590250416982, 0.17690846268610202]
    q42: [0.17690846268610202, -1.0348641229814748, 1.8, 1.7330422978043096, 1.1840277652337481, 0.82862145100134987]
properties:
  dtheta_plus: 1.1642711969103305
  step_length: 0.64999999999999991
  step_height: 0.10000000000000001
  step_duration: 1.1898867928641981
  speed: 0.54627045522151996
  max_abs_torque: 141.94841550226033
  min_normal_force_mg: 0.19999965759715768
  max_friction_ratio: 0.49999996284650761
  swing_clearance_mid: 0.17290810590635394
  cost_of_transport: 0.67177121963485686
  torque_cost: 8127.9220804250226
  zero_dynamics_eigenvalue: 0.59793072084323651
  impact_friction_ratio: 0.350218738201167
  liftoff_velocity: 0.065579845834748032
provenance:
  command: rcbf gait library --clearance-floor 0.06 --descent-rate 0.1 --speed-min 0.3 --friction 0.5 --torso-max 0.6 --reach-r1 0.5 --step-first 0.35 --step-spacing 0.05 --step-count 7 --max-seconds 60 --height-min -0.2 --height-max 0.2 --height-spacing 0.05 --out gaits/heights_grid/m20 --fallback gaits/heights_grid/m15 (step 0.65 m, height 0.1 m, degree 5, started from rabbit_0.65_+0.05.yaml)
  rcbf_version: 0.1.0
  git: 62c4aaf-dirty
  date: 2026-12-22T10:59:15Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 8127.92
  max_constraint_violation: 2.06241e-06
  feasible: true
  evaluations: 1365
  seconds: 0.241472
  nlopt_status: 3
  settings.step_length: 0.65
  settings.step_height: 0.1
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
  constraint.periodicity: -8.89475e-07
  constraint.eigenvalue: -0.302069
  constraint.phase_velocity: -4.36989
  constraint.torque_q31: -0.562586
  constraint.torque_q32: -0.683785
  constraint.torque_q41: -0.104471
  constraint.torque_q42: -0.875005
  constraint.normal_force: 2.06241e-06
  constraint.friction+: -0.186333
  constraint.friction-: 6.02421e-07
  constraint.torso: -1.55782e-08
  constraint.reach: -0.4
  constraint.clearance: 1.02991e-08
  constraint.corner_current_back: -2.5479
  constraint.corner_target_near: 2.94529e-07
  constraint.clearance_mid: -2.45816
  constraint.swing_descent: -4.7259
  constraint.impact_friction+: -0.802431
  constraint.impact_friction-: -0.141363
  constraint.liftoff: -0.0480426
  constraint.speed_min: -0.820916
