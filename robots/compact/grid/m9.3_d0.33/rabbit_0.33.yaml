format: rcbf-gait-1
model:
  file: models/compact.urdf
  load_mass: 9.3000000000000007
  load_position: 0.33000000000000002
  rotor_inertia: false
  femur_length: 0.29999999999999999
  tibia_length: 0.35999999999999999
phase:
  theta_plus: -0.24097879462731459
  theta_minus: 0.26331914298604298
bezier:
  degree: 5
  coefficients:
    q31: [-0.42269687834425235, -0.2193853430539949, 0.023445588083727355, -0.030524159854648802, 0.039646267428152845, 0.17953658058544392]
    q32: [0.17953658058544392, 0.17294546264044858, 0.59262985340974095, -1.0111312226993101, -0.91116591614675535, -0.42269687834425235]
    q41: [0.21882804091002148, 0.059705663578356244, 1.3858585598424997e-16, 8.2113330700550401e-17, 1.2122445069317444e-20, 0.039351675950262684]
    q42: [0.039351675950262684, 0.2323838525477312, 0.044079079630975244, 1.8, 1.2576504345953576, 0.21882804091002148]
properties:
  dtheta_plus: 0.99596270429745382
  step_length: 0.32833333333333331
  step_duration: 0.88917450301163548
  speed: 0.36925635206730262
  max_abs_torque: 15.527462324160428
  min_normal_force_mg: 0.84946948512889864
  max_friction_ratio: 0.35841893511482831
  swing_clearance_mid: 0.070279144000623461
  cost_of_transport: 0.12289316619324425
  torque_cost: 121.25723601961468
  zero_dynamics_eigenvalue: 0.6674208345630176
  impact_friction_ratio: 0.26810923742761383
  liftoff_velocity: 0.36331770294051924
provenance:
  command: rcbf robot init --model models/compact.urdf --out robots/compact --adaptive (load 9.3 kg at 0.33 m) (step 0.328333 m, degree 5, started from the neighbouring load's rabbit_0.33.yaml)
  rcbf_version: 0.1.0
  git: 635a951
  date: 2026-12-22T07:45:51Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 121.256
  max_constraint_violation: 4.60202e-06
  feasible: true
  evaluations: 517
  seconds: 0.158431
  nlopt_status: 3
  settings.step_length: 0.328333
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
  constraint.periodicity: -4.60202e-06
  constraint.eigenvalue: -0.232579
  constraint.phase_velocity: -1.64743
  constraint.torque_q31: -0.992384
  constraint.torque_q32: -0.989284
  constraint.torque_q41: -0.996964
  constraint.torque_q42: -0.99657
  constraint.normal_force: -0.649467
  constraint.friction+: -0.205214
  constraint.friction-: -0.48344
  constraint.clearance: -3.82784e-07
  constraint.clearance_mid: -0.714125
  constraint.swing_descent: -2.84724
  constraint.impact_friction+: -0.838496
  constraint.impact_friction-: -0.320569
  constraint.liftoff: -0.241102
