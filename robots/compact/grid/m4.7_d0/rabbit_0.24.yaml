format: rcbf-gait-1
model:
  file: models/compact.urdf
  load_mass: 4.7000000000000002
  load_position: 0
  rotor_inertia: false
  femur_length: 0.29999999999999999
  tibia_length: 0.35999999999999999
phase:
  theta_plus: -0.1734752877933872
  theta_minus: 0.20184150630504585
bezier:
  degree: 5
  coefficients:
    q31: [-0.31954755823918551, -0.068808226035458275, 0.024626014005286783, 0.022385293924965719, 0.084295641383019537, 0.11558299189638094]
    q32: [0.11558299189638094, 0.064069759858371489, -0.33746275435828055, -0.93467055745798333, -0.7929950480837763, -0.31954755823918551]
    q41: [0.25240551341203482, -0.037083845192081688, 2.3767484948517073e-16, 0.0002156087655569754, 1.6017188912094846e-15, 0.14283829694666605]
    q42: [0.14283829694666605, 0.38023997303069346, 1.8, 1.7999999999999998, 1.3677521684417315, 0.25240551341203482]
properties:
  dtheta_plus: 0.90563878862983227
  step_length: 0.245
  step_duration: 0.6324691713408338
  speed: 0.38737065947514931
  max_abs_torque: 13.63165142653385
  min_normal_force_mg: 0.62713151643232179
  max_friction_ratio: 0.29503685098565352
  swing_clearance_mid: 0.1733944221621975
  cost_of_transport: 0.14482975943974302
  torque_cost: 57.886965133857785
  zero_dynamics_eigenvalue: 0.70655722845366009
  impact_friction_ratio: 0.21513028615753144
  liftoff_velocity: 0.40588279525096427
provenance:
  command: rcbf robot init --model models/compact.urdf --out robots/compact --adaptive (load 4.7 kg at 0 m) (step 0.245 m, degree 5, started from the neighbouring load's rabbit_0.24.yaml)
  rcbf_version: 0.1.0
  git: 635a951
  date: 2026-12-22T07:45:36Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 57.887
  max_constraint_violation: 3.79002e-07
  feasible: true
  evaluations: 539
  seconds: 0.177474
  nlopt_status: 3
  settings.step_length: 0.245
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
  constraint.periodicity: 1.25207e-07
  constraint.eigenvalue: -0.193443
  constraint.phase_velocity: -3.51193
  constraint.torque_q31: -0.997342
  constraint.torque_q32: -0.998375
  constraint.torque_q41: -0.999445
  constraint.torque_q42: -0.991741
  constraint.normal_force: -0.427132
  constraint.friction+: -0.252394
  constraint.friction-: -0.338722
  constraint.clearance: 3.79002e-07
  constraint.clearance_mid: -3.22913
  constraint.swing_descent: -5.37254
  constraint.impact_friction+: -0.796898
  constraint.impact_friction-: -0.376261
  constraint.liftoff: -0.337438
