format: rcbf-gait-1
model:
  file: models/rabbit.yaml
  load_mass: 0
  rotor_inertia: false
  femur_length: 0.40000000000000002
  tibia_length: 0.40000000000000002
phase:
  theta_plus: -0.34248410388572215
  theta_minus: 0.20675510191470853
bezier:
  degree: 5
  coefficients:
    q31: [-1.25707834234893, -2.0613165061861398, -1.1198309056885702, 0.51574232341876258, 0.14069457733668378, -0.41749371482949371]
    q32: [-0.41749371482949371, -1.3919551380012818, -0.29388553790135336, -1.3793124482631138, -1.4985336233283271, -1.25707834234893]
    q41: [0.95463524182599768, 1.1619732293719232, 0.0001568055764100993, 0.36236919456509287, 2.2045026166987017e-18, 0.37394439838798643]
    q42: [0.37394439838798643, 0.91735972289270817, 1.7999532692912585, 1.4371639890840049, 1.8, 0.95463524182599768]
properties:
  dtheta_plus: 0.39435819465903166
  step_length: 0.39999999999999991
  step_height: 0.10000000000000001
  step_duration: 1.4190505807429503
  speed: 0.28187860632182549
  max_abs_torque: 60.46275124388211
  min_normal_force_mg: 0.55307341101505314
  max_friction_ratio: 0.2776877940183986
  swing_clearance_mid: 0.19559050775154108
  cost_of_transport: 0.60809372852299048
  torque_cost: 4250.0992853159496
  zero_dynamics_eigenvalue: 0.44431526587558495
  impact_friction_ratio: 0.14196792100248956
  liftoff_velocity: 0.16960634403723326
provenance:
  command: rcbf gait library --clearance-floor 0.06 --descent-rate 0.1 --step-first 0.3 --step-spacing 0.05 --step-count 8 --max-seconds 60 --height-min -0.2 --height-max 0.2 --height-spacing 0.05 --out gaits/heights (step 0.4 m, height 0.1 m, degree 5, started from rabbit_0.40_+0.05.yaml)
  rcbf_version: 0.1.0
  git: 90ac1b8-dirty
  date: 2026-12-22T07:15:51Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 4250.03
  max_constraint_violation: 3.89768e-06
  feasible: true
  evaluations: 3760
  seconds: 0.590406
  nlopt_status: 3
  settings.step_length: 0.4
  settings.step_height: 0.1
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
  constraint.periodicity: 3.89768e-06
  constraint.eigenvalue: -0.455685
  constraint.phase_velocity: -2.05168
  constraint.torque_q31: -0.90177
  constraint.torque_q32: -0.96061
  constraint.torque_q41: -0.837523
  constraint.torque_q42: -0.993001
  constraint.normal_force: -0.353074
  constraint.friction+: -0.245913
  constraint.friction-: -0.381828
  constraint.clearance: 6.50388e-07
  constraint.corner_current_back: -3.62321
  constraint.corner_target_near: -3.44993
  constraint.clearance_mid: -2.91181
  constraint.swing_descent: -22.925
  constraint.impact_friction+: -0.453485
  constraint.impact_friction-: -0.734602
  constraint.liftoff: -0.282756
