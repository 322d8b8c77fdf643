format: rcbf-gait-1
model:
  file: models/rabbit.yaml
  load_mass: 10
  load_position: 0.23999999999999999
  rotor_inertia: false
  femur_length: 0.40000000000000002
  tibia_length: 0.40000000000000002
phase:
  theta_plus: -0.11348060060418411
  theta_minus: 0.35815196636886704
bezier:
  degree: 5
  coefficients:
    q31: [-0.08857000419877073, 0.094571301492116788, 0.0057395927805809367, 0.22423422639516916, 0.10556124621701553, 0.053607742600250807]
    q32: [0.053607742600250807, -0.093795506337121554, -0.65274475022022072, -0.6211448759146293, -0.3260346569056965, -0.08857000419877073]
    q41: [0.11752774923149988, -0.074124047559680981, 6.496577269317973e-17, 3.5135780302500533e-17, 0.45626723527124341, 0.7764373895795591]
    q42: [0.7764373895795591, 1.2009772765957754, 1.8, 1.8, 0.85650632331320742, 0.11752774923149988]
properties:
  dtheta_plus: 0.7433399479004531
  step_length: 0.35000000000000003
  step_height: -0.10000000000000001
  step_duration: 0.60705624333038588
  speed: 0.57655283813548575
  max_abs_torque: 20.027298577735962
  min_normal_force_mg: 0.2000006814773749
  max_friction_ratio: 0.2635772145659126
  swing_clearance_mid: 0.21923164116572702
  cost_of_transport: 0.19691230133213661
  torque_cost: 109.44795988228528
  zero_dynamics_eigenvalue: 0.35406877716232649
  impact_friction_ratio: 0.18506075915679399
  liftoff_velocity: 0.72393336059361213
provenance:
  command: rcbf gait library --clearance-floor 0.06 --descent-rate 0.1 --friction 0.5 --step-first 0.3 --step-spacing 0.05 --step-count 8 --max-seconds 60 --height-min -0.2 --height-max 0.2 --height-spacing 0.05 --out /tmp/heights_m10f (step 0.35 m, height -0.1 m, degree 5, started from rabbit_0.35_-0.05.yaml)
  rcbf_version: 0.1.0
  git: 1920049-dirty
  date: 2026-12-22T08:05:26Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 109.447
  max_constraint_violation: 9.01973e-06
  feasible: true
  evaluations: 850
  seconds: 0.15038
  nlopt_status: 3
  settings.step_length: 0.35
  settings.step_height: -0.1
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
  constraint.periodicity: -9.01973e-06
  constraint.eigenvalue: -0.545931
  constraint.phase_velocity: -6.2027
  constraint.torque_q31: -0.999169
  constraint.torque_q32: -0.995194
  constraint.torque_q41: -0.982174
  constraint.torque_q42: -0.995455
  constraint.normal_force: 3.47386e-06
  constraint.friction+: -0.0609696
  constraint.friction-: -0.139027
  constraint.clearance: -4.1602e-07
  constraint.corner_previous_front: -0.249973
  constraint.corner_current_front: -3.02711
  constraint.clearance_mid: -3.38463
  constraint.swing_descent: -6.83951
  constraint.impact_friction+: -0.673623
  constraint.impact_friction-: -0.309681
  constraint.liftoff: -0.441267
