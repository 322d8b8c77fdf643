format: rcbf-gait-1
model:
  file: models/rabbit.yaml
  load_mass: 10
  load_position: 0.23999999999999999
  rotor_inertia: false
  femur_length: 0.40000000000000002
  tibia_length: 0.40000000000000002
phase:
  theta_plus: -0.097217346388065701
  theta_minus: 0.30985055615971746
bezier:
  degree: 5
  coefficients:
    q31: [-0.070718876109740231, 0.10044846014382744, -0.02267537159516976, 0.19855163565074047, 0.048424431560548549, -0.028371104118082274]
    q32: [-0.028371104118082274, -0.18438181733557829, -0.75648775900806653, -0.56934452873598607, -0.28979663389610261, -0.070718876109740231]
    q41: [0.11565637936767457, -0.07919150342087454, 2.0196441836094724e-19, 0.038426294019038326, 0.51419082639727021, 0.84509664047992505]
    q42: [0.84509664047992505, 1.2650779226770348, 1.8, 1.7127715632165792, 0.8037265449720522, 0.11565637936767457]
properties:
  dtheta_plus: 0.63803094675148753
  step_length: 0.29999999999999999
  step_height: -0.10000000000000001
  step_duration: 0.59773454189566078
  speed: 0.50189503696503346
  max_abs_torque: 21.73732868754378
  min_normal_force_mg: 0.19959805791813601
  max_friction_ratio: 0.21994265500177487
  swing_clearance_mid: 0.20892263406604078
  cost_of_transport: 0.23094865512231
  torque_cost: 130.27871543822133
  zero_dynamics_eigenvalue: 0.35308349194998334
  impact_friction_ratio: 0.15776746607821743
  liftoff_velocity: 0.70627127459561168
provenance:
  command: rcbf gait library --clearance-floor 0.06 --descent-rate 0.1 --speed-min 0.3 --friction 0.5 --torso-max 0.6 --step-first 0.3 --step-spacing 0.05 --step-count 8 --max-seconds 60 --height-min -0.2 --height-max 0.2 --height-spacing 0.05 --out gaits/heights_grid/m10 (step 0.3 m, height -0.1 m, degree 5, started from rabbit_0.30_-0.05.yaml)
  rcbf_version: 0.1.0
  git: 5f7d850-dirty
  date: 2026-12-22T10:32:48Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 130.278
  max_constraint_violation: 2.01023e-06
  feasible: true
  evaluations: 2552
  seconds: 0.637347
  nlopt_status: 3
  settings.step_length: 0.3
  settings.step_height: -0.1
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
  constraint.periodicity: -2.01023e-06
  constraint.eigenvalue: -0.546917
  constraint.phase_velocity: -4.22208
  constraint.torque_q31: -0.99915
  constraint.torque_q32: -0.994747
  constraint.torque_q41: -0.979
  constraint.torque_q42: -0.995958
  constraint.normal_force: 9.21554e-07
  constraint.friction+: -0.0678216
  constraint.friction-: -0.13208
  constraint.torso: -0.859456
  constraint.clearance: -3.32156e-10
  constraint.corner_previous_front: -0.275763
  constraint.corner_current_front: -2.71488
  constraint.clearance_mid: -3.17845
  constraint.swing_descent: -8.26029
  constraint.impact_friction+: -0.649731
  constraint.impact_friction-: -0.338051
  constraint.liftoff: -0.490214
  constraint.speed_min: -0.672986
