format: rcbf-gait-1
model:
  file: models/rabbit.yaml
  load_mass: 10
  load_position: 0.23999999999999999
  rotor_inertia: false
  femur_length: 0.40000000000000002
  tibia_length: 0.40000000000000002
phase:
  theta_plus: -0.27094736507428629
  theta_minus: 0.57622357953352654
bezier:
  degree: 5
  coefficients:
    q31: [0.068380381368784937, 0.13162335107571074, 0.11811105039805403, 0.47496592478867461, 0.84235729379623236, 0.91138427207007766]
    q32: [0.91138427207007766, 0.8116354218169779, -0.38203507688268579, -1.1551252713927851, 0.017179032998552789, 0.068380381368784937]
    q41: [0.00068950108305793599, -0.078588211050254903, 1.3572076075242585e-15, 1.3193305303066229e-15, 1.371662479716715e-15, 0.0090236088960982397]
    q42: [0.0090236088960982397, 0.16021031096638866, 1.7999999999996472, 1.8, 7.8700252515673149e-14, 0.00068950108305793599]
properties:
  dtheta_plus: 1.0456500751561801
  step_length: 0.65000000000000013
  step_height: -0.10000000000000001
  step_duration: 1.2280460560405879
  speed: 0.52929610970430663
  max_abs_torque: 71.353850657132313
  min_normal_force_mg: 0.98991564809700561
  max_friction_ratio: 0.45636004195650426
  swing_clearance_mid: 0.12009597423871254
  cost_of_transport: 0.2710782797372398
  torque_cost: 1716.5540400862399
  zero_dynamics_eigenvalue: 0.52094260549565019
  impact_friction_ratio: 0.2596069446049909
  liftoff_velocity: 0.55267483391382899
provenance:
  command: rcbf gait library --clearance-floor 0.06 --descent-rate 0.1 --speed-min 0.3 --friction 0.5 --torso-max 0.6 --reach-r1 0.5 --touchdown-forward 0 --contact-pull-mass 200 --step-first 0.3 --step-spacing 0.05 --step-count 8 --max-seconds 60 --height-min -0.2 --height-max 0.2 --height-spacing 0.05 --out gaits/heights_grid_pull --loads 0,5,10,15,20 (load 10 kg) (step 0.65 m, height -0.1 m, degree 5, started from rabbit_0.65_-0.05.yaml)
  rcbf_version: 0.1.0
  git: 36f80cc-dirty
  date: 2026-12-22T13:41:32Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 1716.55
  max_constraint_violation: 9.70967e-06
  feasible: true
  evaluations: 463
  seconds: 0.118259
  nlopt_status: 3
  settings.step_length: 0.65
  settings.step_height: -0.1
  settings.stone_width: 0.05
  settings.corner_clearance: 0.02
  settings.speed: free
  settings.reach_R1: 0.5
  settings.speed_min: 0.3
  settings.contact_pull_mass: 200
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
  constraint.periodicity: -1.01667e-06
  constraint.eigenvalue: -0.379057
  constraint.phase_velocity: -1.61223
  constraint.torque_q31: -0.773935
  constraint.torque_q32: -0.935717
  constraint.torque_q41: -0.935017
  constraint.torque_q42: -0.990819
  constraint.normal_force: -0.79044
  constraint.friction+: -0.0525243
  constraint.friction-: -0.370076
  constraint.torso: -0.398694
  constraint.contact_pull: 9.70967e-06
  constraint.reach: -0.4
  constraint.clearance: -0.0694825
  constraint.corner_previous_front: 6.37292e-08
  constraint.corner_current_front: -2.10573
  constraint.clearance_mid: -1.40192
  constraint.swing_descent: -5.22288
  constraint.touchdown_forward: -2.66045e-06
  constraint.impact_friction+: -0.735235
  constraint.impact_friction-: -0.23268
  constraint.liftoff: -0.331274
  constraint.speed_min: -0.764333
