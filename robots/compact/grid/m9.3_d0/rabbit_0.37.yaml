format: rcbf-gait-1
model:
  file: models/compact.urdf
  load_mass: 9.3000000000000007
  load_position: 0
  rotor_inertia: false
  femur_length: 0.29999999999999999
  tibia_length: 0.35999999999999999
phase:
  theta_plus: -0.2770644745195851
  theta_minus: 0.2925695741925351
bezier:
  degree: 5
  coefficients:
    q31: [-0.57601841518921182, -0.44260844980176817, -0.13038749668030625, -0.060642048186540648, -0.081264446943400015, 0.079130746933316592]
    q32: [0.079130746933316592, 0.1070160723364305, 0.52396868968557886, -0.8264381457746619, -1.0177857605270169, -0.57601841518921182]
    q41: [0.19500236124229467, 0.15507725232135355, 2.334212455051474e-16, 8.4951081514340437e-18, 0.04498832216777239, 0.038275528081877522]
    q42: [0.038275528081877522, 0.15504972676745071, 5.3222844197472762e-18, 1.3366907124971175, 1.1527301273828769, 0.19500236124229467]
properties:
  dtheta_plus: 1.0777182192056753
  step_length: 0.36999999999999994
  step_duration: 0.88924887590012636
  speed: 0.41608149307523612
  max_abs_torque: 19.765652461213474
  min_normal_force_mg: 0.85109095951160973
  max_friction_ratio: 0.40153296318036436
  swing_clearance_mid: 0.049351576202271874
  cost_of_transport: 0.10302221137423556
  torque_cost: 168.60285710633923
  zero_dynamics_eigenvalue: 0.63956879880983963
  impact_friction_ratio: 0.29727484754734368
  liftoff_velocity: 0.38088631431359854
provenance:
  command: rcbf robot init --model models/compact.urdf --out robots/compact --adaptive (load 9.3 kg at 0 m) (step 0.37 m, degree 5, started from the neighbouring load's rabbit_0.37.yaml)
  rcbf_version: 0.1.0
  git: 635a951
  date: 2026-12-22T07:45:40Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 168.601
  max_constraint_violation: 2.8456e-06
  feasible: true
  evaluations: 554
  seconds: 0.176905
  nlopt_status: 3
  settings.step_length: 0.37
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
  constraint.periodicity: -2.8456e-06
  constraint.eigenvalue: -0.260431
  constraint.phase_velocity: -2.6537
  constraint.torque_q31: -0.982636
  constraint.torque_q32: -0.989073
  constraint.torque_q41: -0.996147
  constraint.torque_q42: -0.998422
  constraint.normal_force: -0.65109
  constraint.friction+: -0.168913
  constraint.friction-: -0.457934
  constraint.clearance: 9.38008e-07
  constraint.clearance_mid: -0.203697
  constraint.swing_descent: -2.076
  constraint.impact_friction+: -0.860076
  constraint.impact_friction-: -0.290175
  constraint.liftoff: -0.251335
