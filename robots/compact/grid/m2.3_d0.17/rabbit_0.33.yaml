format: rcbf-gait-1
model:
  file: models/compact.urdf
  load_mass: 2.3000000000000003
  load_position: 0.17000000000000001
  rotor_inertia: false
  femur_length: 0.29999999999999999
  tibia_length: 0.35999999999999999
phase:
  theta_plus: -0.23929954037909168
  theta_minus: 0.26524063293963418
bezier:
  degree: 5
  coefficients:
    q31: [-0.45082672009163771, -0.25837154679125363, -0.033970995511981107, -0.0098179419035183089, 0.037091683701293454, 0.15940856934196912]
    q32: [0.15940856934196912, 0.15449318592624578, 0.37109311974796738, -0.96513527254518383, -0.90159018952704695, -0.45082672009163771]
    q41: [0.23576936356722195, 0.081931695432261725, 2.7697468091765424e-17, 4.8730084133297945e-17, 1.4327735155440946e-16, 0.042085228873805142]
    q42: [0.042085228873805142, 0.216743239968122, 0.29499673172276358, 1.8, 1.2459836543023974, 0.23576936356722195]
properties:
  dtheta_plus: 1.0318487206016667
  step_length: 0.32833333333333331
  step_duration: 0.79015819097207207
  speed: 0.41552860817580028
  max_abs_torque: 12.809839709938126
  min_normal_force_mg: 0.75748448070772378
  max_friction_ratio: 0.36569697272504698
  swing_clearance_mid: 0.080489915608669416
  cost_of_transport: 0.10568545637090389
  torque_cost: 89.714946756730441
  zero_dynamics_eigenvalue: 0.65980018567019716
  impact_friction_ratio: 0.27918185145488628
  liftoff_velocity: 0.37748205797757517
provenance:
  command: rcbf robot init --model models/compact.urdf --out robots/compact --adaptive (load 2.3 kg at 0.17 m) (step 0.328333 m, degree 5, started from the neighbouring load's rabbit_0.33.yaml)
  rcbf_version: 0.1.0
  git: 635a951
  date: 2026-12-22T07:45:41Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 89.714
  max_constraint_violation: 3.73842e-06
  feasible: true
  evaluations: 517
  seconds: 0.162024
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
  constraint.periodicity: -3.73842e-06
  constraint.eigenvalue: -0.2402
  constraint.phase_velocity: -3.10678
  constraint.torque_q31: -0.992707
  constraint.torque_q32: -0.99419
  constraint.torque_q41: -0.997274
  constraint.torque_q42: -0.997604
  constraint.normal_force: -0.557483
  constraint.friction+: -0.17748
  constraint.friction-: -0.392494
  constraint.clearance: -3.84127e-07
  constraint.clearance_mid: -0.963169
  constraint.swing_descent: -2.98093
  constraint.impact_friction+: -0.8468
  constraint.impact_friction-: -0.309002
  constraint.liftoff: -0.257089
