format: rcbf-gait-1
model:
  file: models/rabbit.yaml
  load_mass: 15
  load_position: 0.23999999999999999
  rotor_inertia: false
  femur_length: 0.40000000000000002
  tibia_length: 0.40000000000000002
phase:
  theta_plus: -0.57958161640704886
  theta_minus: 0.074161408203017865
bezier:
  degree: 5
  coefficients:
    q31: [-1.3324042750590128, -2.2133803394811342, -0.90379064537105247, 0.51937377764146075, 0.27257476315548784, -0.25401539900407771]
    q32: [-0.25401539900407771, -1.1213273761796347, 1.1810943092347872, -1.4661496090403874, -1.5, -1.3324042750590128]
    q41: [0.93845494743253932, 1.1358623700563766, 0, 0, 0, 0.089163244542802333]
    q42: [0.089163244542802333, 0.24206045345071178, 1.8, 1.7999999999602803, 1.7999999991970423, 0.93845494743253932]
properties:
  dtheta_plus: 0
  step_length: 0.44999999999999973
  step_height: 0.20000000000000001
  step_duration: 653743.02461006737
  speed: 6.8834386457646333e-07
  max_abs_torque: 289.63140919794495
  min_normal_force_mg: 0.052906861732210229
  max_friction_ratio: 19.102196509201455
  swing_clearance_mid: 0.20590635302212773
  cost_of_transport: 2.5685454048058887
  torque_cost: 28255201435.636398
  zero_dynamics_eigenvalue: 0.48864030040207368
  impact_friction_ratio: 0.091147964943656151
  liftoff_velocity: 0
provenance:
  command: rcbf gait library --clearance-floor 0.06 --descent-rate 0.1 --speed-min 0.3 --friction 0.5 --torso-max 0.6 --step-first 0.35 --step-spacing 0.05 --step-count 7 --max-seconds 60 --height-min -0.2 --height-max 0.2 --height-spacing 0.05 --out gaits/heights_grid/m15 (step 0.45 m, height 0.2 m, degree 5, started from rabbit_0.45_+0.10.yaml)
  rcbf_version: 0.1.0
  git: 5f7d850-dirty
  date: 2026-12-22T10:33:26Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 2.68486e+10
  max_constraint_violation: 722.403
  feasible: false
  evaluations: 471
  seconds: 0.367292
  nlopt_status: 3
  settings.step_length: 0.45
  settings.step_height: 0.2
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
  constraint.periodicity: -1.21205
  constraint.eigenvalue: -0.41136
  constraint.phase_velocity: 722.403
  constraint.torque_q31: 2.7236
  constraint.torque_q32: 0.495182
  constraint.torque_q41: -0.0758355
  constraint.torque_q42: -0.949482
  constraint.normal_force: 0.144117
  constraint.friction+: -0.54427
  constraint.friction-: 1.08624
  constraint.torso: 0.108026
  constraint.clearance: 0.249296
  constraint.corner_current_back: -4.50221
  constraint.corner_target_near: -1.95546
  constraint.clearance_mid: -3.11813
  constraint.swing_descent: -20.134
  constraint.impact_friction+: -0.588708
  constraint.impact_friction-: -0.407164
  constraint.liftoff: -0.181043
  constraint.speed_min: 0.999997
