format: rcbf-gait-1
model:
  file: models/rabbit.yaml
  load_mass: 10
  load_position: 0.23999999999999999
  rotor_inertia: false
  femur_length: 0.40000000000000002
  tibia_length: 0.40000000000000002
phase:
  theta_plus: -0.30570055415178765
  theta_minus: 0.33290820446166924
bezier:
  degree: 5
  coefficients:
    q31: [-0.64735117341626613, -0.59194736832335626, -0.22413445553031144, 0.12997300388932145, -0.052696006771795326, 0.1121521198598687]
    q32: [0.1121521198598687, 0.087306377303553062, -0.054594868078492412, -0.25103117536839287, -1.0268904281135862, -0.64735117341626613]
    q41: [0.26926244492506118, 0.27703582929149773, 0, 0, 0, 0.027473375599705214]
    q42: [0.027473375599705214, 0.15576933172917728, 1.2928910849157649, 0.55197083269799796, 1.1646453503950389, 0.26926244492506118]
properties:
  dtheta_plus: 0.93514913186205584
  step_length: 0.5
  step_duration: 1.0541713208904129
  speed: 0.47430620629830039
  max_abs_torque: 35.67998803439167
  min_normal_force_mg: 0.59590921586887446
  max_friction_ratio: 0.4999997939111972
  swing_clearance_mid: 0.088555754960159994
  cost_of_transport: 0.14362451873062587
  torque_cost: 463.01095375996317
  zero_dynamics_eigenvalue: 0.58455768765464977
  impact_friction_ratio: 0.40186181496477097
  liftoff_velocity: 0.4312812279569388
provenance:
  command: rcbf gait library --clearance-floor 0.06 --descent-rate 0.1 --friction 0.5 --step-first 0.3 --step-spacing 0.05 --step-count 8 --max-seconds 60 --height-min -0.2 --height-max 0.2 --height-spacing 0.05 --out /tmp/heights_m10f (step 0.5 m, degree 5, started from rabbit_0.45.yaml)
  rcbf_version: 0.1.0
  git: 1920049-dirty
  date: 2026-12-22T08:05:16Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 463.01
  max_constraint_violation: 1.91642e-06
  feasible: true
  evaluations: 3111
  seconds: 0.782612
  nlopt_status: 3
  settings.step_length: 0.5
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
  constraint.periodicity: -1.91642e-06
  constraint.eigenvalue: -0.315442
  constraint.phase_velocity: -2.52698
  constraint.torque_q31: -0.962112
  constraint.torque_q32: -0.943419
  constraint.torque_q41: -0.991416
  constraint.torque_q42: -0.96281
  constraint.normal_force: -0.395908
  constraint.friction+: 3.1168e-07
  constraint.friction-: -0.357281
  constraint.clearance: -0.0393473
  constraint.clearance_mid: -0.771115
  constraint.swing_descent: -2.99139
  constraint.impact_friction+: -0.836819
  constraint.impact_friction-: -0.0910604
  constraint.liftoff: -0.288279
