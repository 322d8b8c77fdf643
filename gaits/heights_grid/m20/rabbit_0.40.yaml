format: rcbf-gait-1
model:
  file: models/rabbit.yaml
  load_mass: 20
  load_position: 0.23999999999999999
  rotor_inertia: false
  femur_length: 0.40000000000000002
  tibia_length: 0.40000000000000002
phase:
  theta_plus: -0.23980536766728539
  theta_minus: 0.26745653267420022
bezier:
  degree: 5
  coefficients:
    q31: [-0.43578374682161258, -0.23296575495043703, -0.036645565307956297, 0.039059270782615403, 0.013033279097825859, 0.17302639847581502]
    q32: [0.17302639847581502, 0.21812077344881969, 0.39115158703677139, -0.8149062796784392, -0.86635289087001521, -0.43578374682161258]
    q41: [0.24236809426970357, 0.064679055327212076, 1.1681931226282099e-17, 8.4009759484214232e-17, 1.6171603416346865e-17, 0.039271604357819657]
    q42: [0.039271604357819657, 0.14655454566001802, 0.1963355674026743, 1.8, 1.1861570539699922, 0.24236809426970357]
properties:
  dtheta_plus: 0.90435116170546581
  step_length: 0.39999999999999991
  step_duration: 0.97186793320464593
  speed: 0.4115785554123968
  max_abs_torque: 22.460140200058611
  min_normal_force_mg: 1.0520337085773952
  max_friction_ratio: 0.35903296257957673
  swing_clearance_mid: 0.087924941098303344
  cost_of_transport: 0.17168273999543507
  torque_cost: 258.79733983733712
  zero_dynamics_eigenvalue: 0.68129527183483407
  impact_friction_ratio: 0.33131436132238329
  liftoff_velocity: 0.41467159347647498
provenance:
  command: rcbf gait library --clearance-floor 0.06 --descent-rate 0.1 --speed-min 0.3 --friction 0.5 --torso-max 0.6 --reach-r1 0.5 --step-first 0.35 --step-spacing 0.05 --step-count 7 --max-seconds 60 --height-min -0.2 --height-max 0.2 --height-spacing 0.05 --out gaits/heights_grid/m20 --fallback gaits/heights_grid/m15 (step 0.4 m, degree 5, started from rabbit_0.45.yaml)
  rcbf_version: 0.1.0
  git: 62c4aaf-dirty
  date: 2026-12-22T10:58:58Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 258.796
  max_constraint_violation: 3.29716e-06
  feasible: true
  evaluations: 717
  seconds: 0.153686
  nlopt_status: 3
  settings.step_length: 0.4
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
  constraint.periodicity: -3.29716e-06
  constraint.eigenvalue: -0.218705
  constraint.phase_velocity: -1.5091
  constraint.torque_q31: -0.977579
  constraint.torque_q32: -0.980801
  constraint.torque_q41: -0.993847
  constraint.torque_q42: -0.987817
  constraint.normal_force: -0.852031
  constraint.friction+: -0.148301
  constraint.friction-: -0.426309
  constraint.torso: -0.838217
  constraint.reach: -0.4
  constraint.clearance: -3.65535e-07
  constraint.clearance_mid: -0.758499
  constraint.swing_descent: -3.29104
  constraint.impact_friction+: -0.789131
  constraint.impact_friction-: -0.160126
  constraint.liftoff: -0.31523
  constraint.speed_min: -0.371953
