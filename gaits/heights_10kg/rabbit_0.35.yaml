format: rcbf-gait-1
model:
  file: models/rabbit.yaml
  load_mass: 10
  load_position: 0.23999999999999999
  rotor_inertia: false
  femur_length: 0.40000000000000002
  tibia_length: 0.40000000000000002
phase:
  theta_plus: -0.20314313572697804
  theta_minus: 0.24014895222907523
bezier:
  degree: 5
  coefficients:
    q31: [-0.36938662616593665, -0.13844741475377073, -0.040040811047251261, 0.059805213367216746, 0.066716021094878827, 0.16625593815776463]
    q32: [0.16625593815776463, 0.18832716941629021, -0.1627558602128191, -0.78695431750460332, -0.76477206404278064, -0.36938662616593665]
    q41: [0.2723540973868287, 0.025910336407356016, 3.2418103071954524e-20, 3.8604653880614883e-20, 6.3446403818820374e-18, 0.087653144651532594]
    q42: [0.087653144651532594, 0.22913943092497469, 1.4115774210957475, 1.8, 1.2138579343529992, 0.2723540973868287]
properties:
  dtheta_plus: 0.88406689354500034
  step_length: 0.35000000000000003
  step_duration: 0.82695207841687579
  speed: 0.42324097022652518
  max_abs_torque: 17.650151044264096
  min_normal_force_mg: 0.85758669641861651
  max_friction_ratio: 0.32257834506338628
  swing_clearance_mid: 0.16892516065687696
  cost_of_transport: 0.15938642119443164
  torque_cost: 141.89547514845623
  zero_dynamics_eigenvalue: 0.69864360159199457
  impact_friction_ratio: 0.33221999179370204
  liftoff_velocity: 0.43589105640938153
provenance:
  command: rcbf gait library --clearance-floor 0.06 --descent-rate 0.1 --friction 0.5 --step-first 0.3 --step-spacing 0.05 --step-count 8 --max-seconds 60 --height-min -0.2 --height-max 0.2 --height-spacing 0.05 --out /tmp/heights_m10f (step 0.35 m, degree 5, started from rabbit_0.40.yaml)
  rcbf_version: 0.1.0
  git: 1920049-dirty
  date: 2026-12-22T08:05:15Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 141.894
  max_constraint_violation: 4.0274e-06
  feasible: true
  evaluations: 581
  seconds: 0.125834
  nlopt_status: 3
  settings.step_length: 0.35
  settings.speed: free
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
  constraint.periodicity: -4.0274e-06
  constraint.eigenvalue: -0.201356
  constraint.phase_velocity: -2.30807
  constraint.torque_q31: -0.990607
  constraint.torque_q32: -0.994558
  constraint.torque_q41: -0.997554
  constraint.torque_q42: -0.986154
  constraint.normal_force: -0.657582
  constraint.friction+: -0.170469
  constraint.friction-: -0.322431
  constraint.clearance: -3.47147e-07
  constraint.clearance_mid: -2.3785
  constraint.swing_descent: -4.37127
  constraint.impact_friction+: -0.789777
  constraint.impact_friction-: -0.159223
  constraint.liftoff: -0.371065
