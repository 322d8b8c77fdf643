format: rcbf-gait-1
model:
  file: models/rabbit.yaml
  load_mass: 5
  load_position: 0.23999999999999999
  rotor_inertia: false
  femur_length: 0.40000000000000002
  tibia_length: 0.40000000000000002
phase:
  theta_plus: -0.2049481176752328
  theta_minus: 0.65784791162467626
bezier:
  degree: 5
  coefficients:
    q31: [-0.24215919358061877, -0.02809717140922563, 0.1594859274784502, 0.24546004611421271, 0.46437409894741161, 0.61642885054489072]
    q32: [0.61642885054489072, 0.48153703202237819, -0.024277785599078259, -0.72542387002186459, -0.62073100962473526, -0.24215919358061877]
    q41: [0.14818410963195838, -0.00035053270824192406, 0, 2.6616093955423225e-16, 0.014357446113679355, 0.15660007998075753]
    q42: [0.15660007998075753, 0.5954129435372606, 1.8, 1.8, 1.2939157589714763, 0.14818410963195838]
properties:
  dtheta_plus: 1.2923684755958944
  step_length: 0.6499999999999998
  step_height: -0.14999999999999999
  step_duration: 0.64975463173506942
  speed: 1.0003776321905935
  max_abs_torque: 28.58016904923349
  min_normal_force_mg: 0.19999971257949722
  max_friction_ratio: 0.50004913876243562
  swing_clearance_mid: 0.24501017122389429
  cost_of_transport: 0.15890473591979221
  torque_cost: 101.95048313929145
  zero_dynamics_eigenvalue: 0.32762726192597674
  impact_friction_ratio: 0.33207223847328715
  liftoff_velocity: 0.7517688463845752
provenance:
  command: rcbf gait library --clearance-floor 0.06 --descent-rate 0.1 --speed-min 0.3 --friction 0.5 --torso-max 0.6 --step-first 0.3 --step-spacing 0.05 --step-count 8 --max-seconds 60 --height-min -0.2 --height-max 0.2 --height-spacing 0.05 --out gaits/heights_grid/m5 (step 0.65 m, height -0.15 m, degree 5, started from rabbit_0.65_-0.10.yaml)
  rcbf_version: 0.1.0
  git: 5f7d850-dirty
  date: 2026-12-22T10:32:41Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 101.951
  max_constraint_violation: 9.89666e-06
  feasible: true
  evaluations: 513
  seconds: 0.12604
  nlopt_status: 3
  settings.step_length: 0.65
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
  constraint.periodicity: 8.78077e-07
  constraint.eigenvalue: -0.572373
  constraint.phase_velocity: -22.2475
  constraint.torque_q31: -0.993444
  constraint.torque_q32: -0.99541
  constraint.torque_q41: -0.999363
  constraint.torque_q42: -0.963697
  constraint.normal_force: 7.71866e-08
  constraint.friction+: 9.89666e-06
  constraint.friction-: -0.20001
  constraint.torso: -0.938532
  constraint.clearance: 8.41383e-07
  constraint.corner_previous_front: -0.192194
  constraint.corner_current_front: -3.60478
  constraint.clearance_mid: -3.9002
  constraint.swing_descent: -3.70081
  constraint.impact_friction+: -0.789671
  constraint.impact_friction-: -0.15937
  constraint.liftoff: -0.28123
  constraint.speed_min: -2.33459
