format: rcbf-gait-1
model:
  file: models/rabbit.yaml
  load_mass: 20
  load_position: 0.23999999999999999
  rotor_inertia: false
  femur_length: 0.40000000000000002
  tibia_length: 0.40000000000000002
phase:
  theta_plus: -0.36554125495239598
  theta_minus: 0.28581833663998668
bezier:
  degree: 5
  coefficients:
    q31: [-0.98594822733240894, -1.1987894524090486, -0.3769613475096763, 0.35760178012236316, -0.14594326872636951, -0.077814414702327306]
    q32: [-0.077814414702327306, -0.28628946249586362, 0.080800558710147713, -0.83432976476099185, -1.5, -0.98594822733240894]
    q41: [0.56752169081962633, 0.7582007449548831, 5.3088637002110528e-17, 0, 1.2102406750369443e-16, 0.053973248744228396]
    q42: [0.053973248744228396, 0.21698646682762335, 1.8, 1.799999999999998, 1.7651694386945511, 0.56752169081962633]
properties:
  dtheta_plus: 0.72720112560357419
  step_length: 0.5
  step_height: 0.050000000000000003
  step_duration: 1.3404669505373283
  speed: 0.37300434732805177
  max_abs_torque: 69.628459450649601
  min_normal_force_mg: 1.0937073501171859
  max_friction_ratio: 0.39106677641931964
  swing_clearance_mid: 0.23007535921292938
  cost_of_transport: 0.36462658655916064
  torque_cost: 2893.1283463529435
  zero_dynamics_eigenvalue: 0.54682413929418205
  impact_friction_ratio: 0.29026024629324948
  liftoff_velocity: 0.2497843994075083
provenance:
  command: rcbf gait library --clearance-floor 0.06 --descent-rate 0.1 --speed-min 0.3 --friction 0.5 --torso-max 0.6 --reach-r1 0.5 --step-first 0.35 --step-spacing 0.05 --step-count 7 --max-seconds 60 --height-min -0.2 --height-max 0.2 --height-spacing 0.05 --out gaits/heights_grid/m20 --fallback gaits/heights_grid/m15 (step 0.5 m, height 0.05 m, degree 5, started from rabbit_0.50.yaml)
  rcbf_version: 0.1.0
  git: 62c4aaf-dirty
  date: 2026-12-22T10:59:08Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 2893.12
  max_constraint_violation: 3.75196e-06
  feasible: true
  evaluations: 733
  seconds: 0.118183
  nlopt_status: 3
  settings.step_length: 0.5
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
  constraint.periodicity: -3.75196e-06
  constraint.eigenvalue: -0.353176
  constraint.phase_velocity: -0.66595
  constraint.torque_q31: -0.786508
  constraint.torque_q32: -0.941548
  constraint.torque_q41: -0.885507
  constraint.torque_q42: -0.981987
  constraint.normal_force: -0.893706
  constraint.friction+: -0.11914
  constraint.friction-: -0.437913
  constraint.torso: -0.315887
  constraint.reach: -0.4
  constraint.clearance: -1.22819e-07
  constraint.corner_current_back: -4.25088
  constraint.corner_target_near: -1.65873e-06
  constraint.clearance_mid: -3.60151
  constraint.swing_descent: -9.86732
  constraint.impact_friction+: -0.758936
  constraint.impact_friction-: -0.201426
  constraint.liftoff: -0.211572
  constraint.speed_min: -0.243393
