format: rcbf-gait-1
model:
  file: models/rabbit.yaml
  load_mass: 0
  rotor_inertia: false
  femur_length: 0.40000000000000002
  tibia_length: 0.40000000000000002
phase:
  theta_plus: -0.29714285579356225
  theta_minus: 0.47674675941672934
bezier:
  degree: 5
  coefficients:
    q31: [-0.59175651782033734, -0.530000446847531, -0.16688557878931773, 0.09932417568116228, 0.10610500371529104, 0.27148764702598466]
    q32: [0.27148764702598466, 0.19732565369524832, 0.14560947905168747, -0.77311271250990676, -0.90656853092751488, -0.59175651782033734]
    q41: [0.21062748382175223, 0.20167391448749697, 3.2426115286789126e-17, 2.226341398563203e-17, 0, 0.031918384549691439]
    q42: [0.031918384549691439, 0.22328414929678714, 0.95402100562341241, 1.8, 1.1628382400456418, 0.21062748382175223]
properties:
  dtheta_plus: 1.1073569170526454
  step_length: 0.60000000000000009
  step_height: -0.050000000000000003
  step_duration: 0.87132133864803873
  speed: 0.68860932630316762
  max_abs_torque: 18.701349453048451
  min_normal_force_mg: 0.44582517588045883
  max_friction_ratio: 0.60001458192586699
  swing_clearance_mid: 0.16370241001495517
  cost_of_transport: 0.1199832926642454
  torque_cost: 177.44624758656431
  zero_dynamics_eigenvalue: 0.45341002728107538
  impact_friction_ratio: 0.46426340594569943
  liftoff_velocity: 0.58084709325382322
provenance:
  command: rcbf gait library --clearance-floor 0.06 --descent-rate 0.1 --step-first 0.3 --step-spacing 0.05 --step-count 8 --max-seconds 60 --height-min -0.2 --height-max 0.2 --height-spacing 0.05 --out gaits/heights (step 0.6 m, height -0.05 m, degree 5, started from rabbit_0.60.yaml)
  rcbf_version: 0.1.0
  git: 90ac1b8-dirty
  date: 2026-12-22T07:15:58Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 177.447
  max_constraint_violation: 6.46512e-06
  feasible: true
  evaluations: 681
  seconds: 0.107188
  nlopt_status: 3
  settings.step_length: 0.6
  settings.step_height: -0.05
  settings.stone_width: 0.05
  settings.corner_clearance: 0.02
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
  constraint.periodicity: 9.51277e-07
  constraint.eigenvalue: -0.44659
  constraint.phase_velocity: -8.03013
  constraint.torque_q31: -0.984944
  constraint.torque_q32: -0.99386
  constraint.torque_q41: -0.997152
  constraint.torque_q42: -0.993458
  constraint.normal_force: -0.245825
  constraint.friction+: 6.46512e-06
  constraint.friction-: -0.358946
  constraint.clearance: 1.35759e-06
  constraint.corner_previous_front: -0.624673
  constraint.corner_current_front: -2.25757
  constraint.clearance_mid: -2.27405
  constraint.swing_descent: -2.32865
  constraint.impact_friction+: -0.965305
  constraint.impact_friction-: -0.123115
  constraint.liftoff: -0.296255
