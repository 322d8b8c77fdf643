format: rcbf-gait-1
model:
  file: models/compact.urdf
  load_mass: 2.3000000000000003
  load_position: 0.33000000000000002
  rotor_inertia: false
  femur_length: 0.29999999999999999
  tibia_length: 0.35999999999999999
phase:
  theta_plus: -0.27570338874884975
  theta_minus: 0.29414362337195354
bezier:
  degree: 5
  coefficients:
    q31: [-0.52517479777397802, -0.41439139899967015, -0.080696511298540996, -0.027954948458738069, -0.00098018390285280633, 0.14227176284089754]
    q32: [0.14227176284089754, 0.12402975973461404, 0.53660719589840422, -0.82341179825475319, -0.92252046332705429, -0.52517479777397802]
    q41: [0.21100060944468749, 0.20761166490034874, 1.6203094445744594e-16, 2.4091459770646407e-18, 1.1301128286784417e-20, 0.032132858140822063]
    q42: [0.032132858140822063, 0.23042958340230318, 2.9064437037689052e-20, 1.3997924506004011, 1.053563820607258, 0.21100060944468749]
properties:
  dtheta_plus: 1.0493713715629951
  step_length: 0.37
  step_duration: 0.86902308409165074
  speed: 0.42576544486933132
  max_abs_torque: 17.26894374591399
  min_normal_force_mg: 0.63147671657148652
  max_friction_ratio: 0.44549493204075841
  swing_clearance_mid: 0.049440393317532638
  cost_of_transport: 0.091372106621936205
  torque_cost: 145.50334756478406
  zero_dynamics_eigenvalue: 0.629107444759749
  impact_friction_ratio: 0.30491857866972405
  liftoff_velocity: 0.36499985734858342
provenance:
  command: rcbf robot init --model models/compact.urdf --out robots/compact --adaptive (load 2.3 kg at 0.33 m) (step 0.37 m, degree 5, started from the neighbouring load's rabbit_0.37.yaml)
  rcbf_version: 0.1.0
  git: 635a951
  date: 2026-12-22T07:45:47Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 145.502
  max_constraint_violation: 4.04363e-06
  feasible: true
  evaluations: 532
  seconds: 0.170498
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
  constraint.periodicity: -4.04363e-06
  constraint.eigenvalue: -0.270893
  constraint.phase_velocity: -2.95523
  constraint.torque_q31: -0.986746
  constraint.torque_q32: -0.991139
  constraint.torque_q41: -0.9949
  constraint.torque_q42: -0.999022
  constraint.normal_force: -0.431475
  constraint.friction+: -0.0975651
  constraint.friction-: -0.405516
  constraint.clearance: 5.52971e-07
  constraint.clearance_mid: -0.205863
  constraint.swing_descent: -2.24718
  constraint.impact_friction+: -0.865574
  constraint.impact_friction-: -0.282252
  constraint.liftoff: -0.230743
