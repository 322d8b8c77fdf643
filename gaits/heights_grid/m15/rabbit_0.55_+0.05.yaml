format: rcbf-gait-1
model:
  file: models/rabbit.yaml
  load_mass: 15
  load_position: 0.23999999999999999
  rotor_inertia: false
  femur_length: 0.40000000000000002
  tibia_length: 0.40000000000000002
phase:
  theta_plus: -0.40100122210198491
  theta_minus: 0.3165149237911028
bezier:
  degree: 5
  coefficients:
    q31: [-1.0918859360727511, -1.3786292117629817, -0.54226038232071405, 0.45560835893731244, -0.2083665407448923, -0.12743906230183977]
    q32: [-0.12743906230183977, -0.31879613621269859, -0.11156423733176604, -0.71294032541595675, -1.5, -1.0918859360727511]
    q41: [0.53769760683514678, 0.88717687477034923, 2.2848713752184752e-17, 0, 0, 0.04383615107949964]
    q42: [0.04383615107949964, 0.19614038198360076, 1.8, 1.8, 1.4245039786289797, 0.53769760683514678]
properties:
  dtheta_plus: 0.81381829988855015
  step_length: 0.55000000000000004
  step_height: 0.050000000000000003
  step_duration: 1.3306057685131696
  speed: 0.41334557012673617
  max_abs_torque: 70.382217707619617
  min_normal_force_mg: 0.90491350231070267
  max_friction_ratio: 0.49999990695862218
  swing_clearance_mid: 0.21338303617590748
  cost_of_transport: 0.32707440751645694
  torque_cost: 2651.2408906573273
  zero_dynamics_eigenvalue: 0.50390531189985577
  impact_friction_ratio: 0.3047922026424163
  liftoff_velocity: 0.25640423710746096
provenance:
  command: rcbf gait library --clearance-floor 0.06 --descent-rate 0.1 --speed-min 0.3 --friction 0.5 --torso-max 0.6 --step-first 0.35 --step-spacing 0.05 --step-count 7 --max-seconds 60 --height-min -0.2 --height-max 0.2 --height-spacing 0.05 --out gaits/heights_grid/m15 (step 0.55 m, height 0.05 m, degree 5, started from rabbit_0.55.yaml)
  rcbf_version: 0.1.0
  git: 5f7d850-dirty
  date: 2026-12-22T10:33:29Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 2651.23
  max_constraint_violation: 2.53132e-06
  feasible: true
  evaluations: 615
  seconds: 0.0958766
  nlopt_status: 3
  settings.step_length: 0.55
  settings.step_height: 0.05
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
  constraint.periodicity: -2.53132e-06
  constraint.eigenvalue: -0.396095
  constraint.phase_velocity: -1.14963
  constraint.torque_q31: -0.780103
  constraint.torque_q32: -0.937676
  constraint.torque_q41: -0.92367
  constraint.torque_q42: -0.988277
  constraint.normal_force: -0.704913
  constraint.friction+: 4.31297e-07
  constraint.friction-: -0.341065
  constraint.torso: -0.161339
  constraint.clearance: -2.38515e-08
  constraint.corner_current_back: -3.71814
  constraint.corner_target_near: -9.60894e-08
  constraint.clearance_mid: -3.26766
  constraint.swing_descent: -7.67251
  constraint.impact_friction+: -0.769828
  constraint.impact_friction-: -0.186727
  constraint.liftoff: -0.192723
  constraint.speed_min: -0.37785
