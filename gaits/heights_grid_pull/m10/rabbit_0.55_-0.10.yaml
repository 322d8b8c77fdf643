format: rcbf-gait-1
model:
  file: models/rabbit.yaml
  load_mass: 10
  load_position: 0.23999999999999999
  rotor_inertia: false
  femur_length: 0.40000000000000002
  tibia_length: 0.40000000000000002
phase:
  theta_plus: -0.26873875669759367
  theta_minus: 0.46596731219307197
bezier:
  degree: 5
  coefficients:
    q31: [-0.13687967566700679, -0.075080459015081702, -0.22281352403705185, 0.65509977179777201, 0.15678600213454136, 0.25102797209987615]
    q32: [0.25102797209987615, 0.26201616558310775, -0.82079541155950642, -0.26765979702357945, -0.24346289918618852, -0.13687967566700679]
    q41: [0.0072086710738484827, -0.00934503737268556, 1.8065772808923894e-16, 5.5627279448326392e-16, 0.61747308048608496, 0.70080551332141383]
    q42: [0.70080551332141383, 0.71055452414548104, 1.7999999999999989, 0.90057026920929184, 5.5308498598627236e-17, 0.0072086710738484827]
properties:
  dtheta_plus: 0.92371459860295602
  step_length: 0.55000000000000027
  step_height: -0.10000000000000001
  step_duration: 1.4690878344657998
  speed: 0.37438197165385634
  max_abs_torque: 58.059623412077784
  min_normal_force_mg: 1.000149009562245
  max_friction_ratio: 0.49999999148995145
  swing_clearance_mid: 0.089000028822039334
  cost_of_transport: 0.20397857674395678
  torque_cost: 1716.6447485704007
  zero_dynamics_eigenvalue: 0.50963536049354685
  impact_friction_ratio: 0.25466348687366958
  liftoff_velocity: 0.43578500663091657
provenance:
  command: rcbf gait library --clearance-floor 0.06 --descent-rate 0.1 --speed-min 0.3 --friction 0.5 --torso-max 0.6 --reach-r1 0.5 --touchdown-forward 0 --contact-pull-mass 200 --step-first 0.3 --step-spacing 0.05 --step-count 8 --max-seconds 60 --height-min -0.2 --height-max 0.2 --height-spacing 0.05 --out gaits/heights_grid_pull --loads 0,5,10,15,20 (load 10 kg) (step 0.55 m, height -0.1 m, degree 5, started from rabbit_0.55_-0.05.yaml)
  rcbf_version: 0.1.0
  git: 36f80cc-dirty
  date: 2026-12-22T13:41:21Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 1716.64
  max_constraint_violation: 3.59701e-06
  feasible: true
  evaluations: 512
  seconds: 0.127607
  nlopt_status: 3
  settings.step_length: 0.55
  settings.step_height: -0.1
  settings.stone_width: 0.05
  settings.corner_clearance: 0.02
  settings.speed: free
  settings.reach_R1: 0.5
  settings.speed_min: 0.3
  settings.contact_pull_mass: 200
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
  constraint.periodicity: -2.1171e-06
  constraint.eigenvalue: -0.390365
  constraint.phase_velocity: -0.000156287
  constraint.torque_q31: -0.929696
  constraint.torque_q32: -0.97287
  constraint.torque_q41: -0.852144
  constraint.torque_q42: -0.987589
  constraint.normal_force: -0.802141
  constraint.friction+: 2.48019e-07
  constraint.friction-: -0.39143
  constraint.torso: -0.67339
  constraint.contact_pull: 3.59701e-06
  constraint.reach: -0.4
  constraint.clearance: 2.4336e-09
  constraint.corner_previous_front: 6.83738e-09
  constraint.corner_current_front: -1.48776
  constraint.clearance_mid: -0.780001
  constraint.swing_descent: -4.8232
  constraint.touchdown_forward: 2.78482e-08
  constraint.impact_friction+: -0.731322
  constraint.impact_friction-: -0.237748
  constraint.liftoff: -0.261324
  constraint.speed_min: -0.247976
