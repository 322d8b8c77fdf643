format: rcbf-gait-1
model:
  file: models/compact.urdf
  load_mass: 4.7000000000000002
  load_position: 0.5
  rotor_inertia: false
  femur_length: 0.29999999999999999
  tibia_length: 0.35999999999999999
phase:
  theta_plus: -0.39221501600668918
  theta_minus: 0.381878788979645
bezier:
  degree: 5
  coefficients:
    q31: [-0.70930611669481614, -0.62635211566997306, -0.13522994554847645, -0.25651060604276288, -0.48313974538731919, 0.023976017996979793]
    q32: [0.023976017996979793, 0.4591468711810352, 0.88245784692694518, -1.4263454501560686, -1.1689433757748606, -0.70930611669481614]
    q41: [0.18901608523754207, 0.41525879121860976, 0, 0, 0.70003363673239294, 0.2637569091257026]
    q42: [0.2637569091257026, -0.23124384826200339, 0, 1.6979155774486172, 0.85368357904621883, 0.18901608523754207]
properties:
  dtheta_plus: 1.6941132525335434
  step_length: 0.49500000000000011
  step_duration: 0.80951316597512291
  speed: 0.61147862790314633
  max_abs_torque: 44.032629748406684
  min_normal_force_mg: 0.83293198616638531
  max_friction_ratio: 0.36689781915714581
  swing_clearance_mid: 0.051279958560975225
  cost_of_transport: 0.1903801448283414
  torque_cost: 495.75427850642171
  zero_dynamics_eigenvalue: 0.66130230310024862
  impact_friction_ratio: 0.39510610737723223
  liftoff_velocity: 0.44044650858896489
provenance:
  command: rcbf robot init --model models/compact.urdf --out robots/compact --adaptive (load 4.7 kg at 0.5 m) (step 0.495 m, degree 5, started from the neighbouring load's rabbit_0.49.yaml)
  rcbf_version: 0.1.0
  git: 635a951
  date: 2026-12-22T07:45:54Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 495.751
  max_constraint_violation: 4.77018e-06
  feasible: true
  evaluations: 532
  seconds: 0.170664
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
  constraint.periodicity: -4.77018e-06
  constraint.eigenvalue: -0.238698
  constraint.phase_velocity: -6.80364
  constraint.torque_q31: -0.913827
  constraint.torque_q32: -0.98645
  constraint.torque_q41: -0.974295
  constraint.torque_q42: -0.995245
  constraint.normal_force: -0.63293
  constraint.friction+: -0.194281
  constraint.friction-: -0.258318
  constraint.clearance: 5.93121e-07
  constraint.clearance_mid: -0.250731
  constraint.swing_descent: -1.756
  constraint.impact_friction+: -0.925486
  constraint.impact_friction-: -0.190559
  constraint.liftoff: -0.168174
