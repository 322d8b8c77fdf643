format: rcbf-gait-1
model:
  file: models/rabbit.yaml
  load_mass: 10
  load_position: 0.23999999999999999
  rotor_inertia: false
  femur_length: 0.40000000000000002
  tibia_length: 0.40000000000000002
phase:
  theta_plus: -0.1928695150124298
  theta_minus: 0.52639014170238552
bezier:
  degree: 5
  coefficients:
    q31: [-0.20892333732215065, 0.02542891213534873, 0.12332357952072993, 0.14462805941835644, 0.33621328248650151, 0.42360566029440749]
    q32: [0.42360566029440749, 0.3053307110439975, -0.1676208432340423, -0.83927623894831216, -0.57678097070811751, -0.20892333732215065]
    q41: [0.13921144216781228, -0.040959265813622275, 3.2429318130120931e-18, 0, 0.084745458394337239, 0.31267276036432667]
    q42: [0.31267276036432667, 0.75975018624284396, 1.8, 1.8, 1.1620343745716841, 0.13921144216781228]
properties:
  dtheta_plus: 1.1944794016468556
  step_length: 0.54999999999999993
  step_height: -0.10000000000000001
  step_duration: 0.63350498054480642
  speed: 0.86818575526747521
  max_abs_torque: 22.939415983739657
  min_normal_force_mg: 0.20000002096410013
  max_friction_ratio: 0.50004657361971117
  swing_clearance_mid: 0.22987488674317988
  cost_of_transport: 0.15082507890702457
  torque_cost: 85.48317464604267
  zero_dynamics_eigenvalue: 0.38387599121735155
  impact_friction_ratio: 0.30282672298881058
  liftoff_velocity: 0.7691330750756955
provenance:
  command: rcbf gait library --clearance-floor 0.06 --descent-rate 0.1 --speed-min 0.3 --friction 0.5 --torso-max 0.6 --step-first 0.3 --step-spacing 0.05 --step-count 8 --max-seconds 60 --height-min -0.2 --height-max 0.2 --height-spacing 0.05 --out gaits/heights_grid/m10 (step 0.55 m, height -0.1 m, degree 5, started from rabbit_0.55_-0.05.yaml)
  rcbf_version: 0.1.0
  git: 5f7d850-dirty
  date: 2026-12-22T10:33:04Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 85.4832
  max_constraint_violation: 9.3316e-06
  feasible: true
  evaluations: 647
  seconds: 0.157035
  nlopt_status: 3
  settings.step_length: 0.55
  settings.step_height: -0.1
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
  constraint.periodicity: 6.24018e-07
  constraint.eigenvalue: -0.516124
  constraint.phase_velocity: -16.0518
  constraint.torque_q31: -0.997027
  constraint.torque_q32: -0.996635
  constraint.torque_q41: -0.999278
  constraint.torque_q42: -0.976613
  constraint.normal_force: -2.86481e-07
  constraint.friction+: 9.3316e-06
  constraint.friction-: -0.20001
  constraint.torso: -0.910747
  constraint.clearance: 8.17767e-07
  constraint.corner_previous_front: -0.273432
  constraint.corner_current_front: -3.43496
  constraint.clearance_mid: -3.5975
  constraint.swing_descent: -3.62689
  constraint.impact_friction+: -0.768368
  constraint.impact_friction-: -0.18871
  constraint.liftoff: -0.336975
  constraint.speed_min: -1.89395
