format: rcbf-gait-1
model:
  file: models/rabbit.yaml
  load_mass: 10
  load_position: 0
  rotor_inertia: false
  femur_length: 0.40000000000000002
  tibia_length: 0.40000000000000002
phase:
  theta_plus: -0.20322739937113765
  theta_minus: 0.24003636148418195
bezier:
  degree: 5
  coefficients:
    q31: [-0.38780774696395137, -0.15443997926312256, -0.065030775124609558, 0.072673812653928679, 0.065711977551400846, 0.14814386020552656]
    q32: [0.14814386020552656, 0.17379184747720322, -0.20625595457889409, -0.77160571310409454, -0.7827957123765038, -0.38780774696395137]
    q41: [0.27107792959418292, 0.011725216966426033, 8.7759303200793938e-17, 2.005643584492647e-16, 1.3044539228338437e-18, 0.085702236965866332]
    q42: [0.085702236965866332, 0.210407628145793, 1.4577838268371406, 1.8, 1.2712192037824217, 0.27107792959418292]
properties:
  dtheta_plus: 0.89711721736446515
  step_length: 0.34999999999999992
  step_duration: 0.79503419585014579
  speed: 0.44023263631539522
  max_abs_torque: 15.783332918982651
  min_normal_force_mg: 0.81592861310262255
  max_friction_ratio: 0.30490861943622033
  swing_clearance_mid: 0.17416717703873663
  cost_of_transport: 0.15282603311479645
  torque_cost: 124.45955366383789
  zero_dynamics_eigenvalue: 0.70165931726568864
  impact_friction_ratio: 0.33435779610095767
  liftoff_velocity: 0.44375844805092862
provenance:
  command: rcbf gait grid --clearance-floor 0.06 --descent-rate 0.1 --out gaits/grid (load 10 kg at 0 m) (step 0.35 m, degree 5, started from the neighbouring load's rabbit_0.35.yaml)
  rcbf_version: 0.1.0
  git: ac2c052-dirty
  date: 2026-12-17T05:56:34Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 124.458
  max_constraint_violation: 5.4979e-06
  feasible: true
  evaluations: 554
  seconds: 0.254847
  nlopt_status: 3
  settings.step_length: 0.35
  settings.speed: free
  settings.degree: 5
  settings.torque_limit: 150
  settings.min_normal_fraction: 0.2
  settings.friction: 0.6
  settings.clearance_mid: 0.05
  settings.clearance_floor: 0.06
  settings.max_eigenvalue: 0.9
  settings.samples: 26
  settings.steps: 100
  settings.final_steps: 400
  settings.final_samples: 201
  constraint.periodicity: -5.4979e-06
  constraint.eigenvalue: -0.198341
  constraint.phase_velocity: -2.75088
  constraint.torque_q31: -0.991116
  constraint.torque_q32: -0.995543
  constraint.torque_q41: -0.998744
  constraint.torque_q42: -0.988928
  constraint.normal_force: -0.615921
  constraint.friction+: -0.318285
  constraint.friction-: -0.389283
  constraint.clearance: 3.56938e-07
  constraint.clearance_mid: -2.48334
  constraint.swing_descent: -4.47585
  constraint.impact_friction+: -0.886137
  constraint.impact_friction-: -0.251933
  constraint.liftoff: -0.399265
