format: rcbf-gait-1
model:
  file: models/rabbit.yaml
  load_mass: 10
  load_position: 0.23999999999999999
  rotor_inertia: false
  femur_length: 0.40000000000000002
  tibia_length: 0.40000000000000002
phase:
  theta_plus: -0.094181569099879264
  theta_minus: 0.49999308562835748
bezier:
  degree: 5
  coefficients:
    q31: [-0.024436143971109714, 0.18064016545816453, 0.0003205131964494056, 0.32492025763017718, 0.1271785896401304, 0.074463492790646069]
    q32: [0.074463492790646069, -0.078058269216228299, -0.75166120809715053, -0.30655774861678287, -0.2763967628804383, -0.024436143971109714]
    q41: [0.12972663627514286, -0.18420374564747166, 1.1257997620018161e-16, 0.31807379122651253, 0.81710278858141494, 1.1202766722081048]
    q42: [1.1202766722081048, 1.4855996123211208, 1.8, 1.8, 1.0986138798685317, 0.12972663627514286]
properties:
  dtheta_plus: 0.62549872199243706
  step_length: 0.40000000000000008
  step_height: -0.20000000000000001
  step_duration: 0.70476901074177456
  speed: 0.5675618449497335
  max_abs_torque: 30.939695657000605
  min_normal_force_mg: 0.19999528618690438
  max_friction_ratio: 0.24655976417336781
  swing_clearance_mid: 0.24255672369008954
  cost_of_transport: 0.36053268416533824
  torque_cost: 310.38542852690136
  zero_dynamics_eigenvalue: 0.21656645086572934
  impact_friction_ratio: 0.1585371710401674
  liftoff_velocity: 0.62074972255241734
provenance:
  command: rcbf gait library --clearance-floor 0.06 --descent-rate 0.1 --friction 0.5 --step-first 0.3 --step-spacing 0.05 --step-count 8 --max-seconds 60 --height-min -0.2 --height-max 0.2 --height-spacing 0.05 --out /tmp/heights_m10f (step 0.4 m, height -0.2 m, degree 5, started from rabbit_0.40_-0.15.yaml)
  rcbf_version: 0.1.0
  git: 1920049-dirty
  date: 2026-12-22T08:05:30Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 310.385
  max_constraint_violation: 5.12296e-06
  feasible: true
  evaluations: 911
  seconds: 0.209714
  nlopt_status: 3
  settings.step_length: 0.4
  settings.step_height: -0.2
  settings.stone_width: 0.05
  settings.corner_clearance: 0.02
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
  constraint.periodicity: -1.86433e-06
  constraint.eigenvalue: -0.683434
  constraint.phase_velocity: -4.80678
  constraint.torque_q31: -0.99331
  constraint.torque_q32: -0.991732
  constraint.torque_q41: -0.988342
  constraint.torque_q42: -0.957455
  constraint.normal_force: 5.12296e-06
  constraint.friction+: -0.102179
  constraint.friction-: -0.0648467
  constraint.clearance: -1.12891e-06
  constraint.corner_previous_front: -0.112409
  constraint.corner_current_front: -3.63305
  constraint.clearance_mid: -3.85113
  constraint.swing_descent: -7.76931
  constraint.impact_friction+: -0.650414
  constraint.impact_friction-: -0.337251
  constraint.liftoff: -0.278688
