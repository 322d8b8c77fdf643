format: rcbf-gait-1
model:
  file: models/compact.urdf
  load_mass: 9.3000000000000007
  load_position: 0.5
  rotor_inertia: false
  femur_length: 0.29999999999999999
  tibia_length: 0.35999999999999999
phase:
  theta_plus: -0.39402147030712181
  theta_minus: 0.38016782582772235
bezier:
  degree: 5
  coefficients:
    q31: [-0.65850743231638009, -0.56827453330048949, -0.083325698659503303, -0.24231642198880077, -0.4664661432168663, 0.06093258395462231]
    q32: [0.06093258395462231, 0.52483603696927106, 0.97753578027294841, -1.466247690958808, -1.1320827839870569, -0.65850743231638009]
    q41: [0.17606473203893586, 0.40110372573733066, 0, 4.2812115648666136e-17, 0.73682439320682902, 0.27632969420869902]
    q42: [0.27632969420869902, -0.25967766247160029, 4.1611089103908542e-17, 1.7398272470591509, 0.82587685441616365, 0.17606473203893586]
properties:
  dtheta_plus: 1.753362920343708
  step_length: 0.49500000000000005
  step_duration: 0.80376878046389322
  speed: 0.61584875157046037
  max_abs_torque: 49.504678675069499
  min_normal_force_mg: 0.90697858572247014
  max_friction_ratio: 0.35772442421084005
  swing_clearance_mid: 0.05153195085197021
  cost_of_transport: 0.22313473485351287
  torque_cost: 628.11384089375986
  zero_dynamics_eigenvalue: 0.69134357663652823
  impact_friction_ratio: 0.39343278208550408
  liftoff_velocity: 0.43082517370450446
provenance:
  command: rcbf robot init --model models/compact.urdf --out robots/compact --adaptive (load 9.3 kg at 0.5 m) (step 0.495 m, degree 5, started from the neighbouring load's rabbit_0.49.yaml)
  rcbf_version: 0.1.0
  git: 635a951
  date: 2026-12-22T07:45:57Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 628.11
  max_constraint_violation: 5.14273e-06
  feasible: true
  evaluations: 498
  seconds: 0.158683
  nlopt_status: 3
  settings.step_length: 0.495
  settings.speed: free
  settings.degree: 5
  settings.torque_limit: 150
  settings.min_normal_fraction: 0.2
  settings.friction: 0.6
  settings.clearance_mid: 0.041
  settings.clearance_floor: 0.049
  settings.max_eigenvalue: 0.9
  settings.samples: 26
  settings.steps: 100
  settings.final_steps: 400
  settings.final_samples: 201
  constraint.periodicity: -5.14273e-06
  constraint.eigenvalue: -0.208656
  constraint.phase_velocity: -6.78012
  constraint.torque_q31: -0.891077
  constraint.torque_q32: -0.98245
  constraint.torque_q41: -0.958291
  constraint.torque_q42: -0.993408
  constraint.normal_force: -0.706976
  constraint.friction+: -0.224215
  constraint.friction-: -0.293831
  constraint.clearance: 5.21791e-07
  constraint.clearance_mid: -0.256877
  constraint.swing_descent: -1.759
  constraint.impact_friction+: -0.924458
  constraint.impact_friction-: -0.192225
  constraint.liftoff: -0.155531
