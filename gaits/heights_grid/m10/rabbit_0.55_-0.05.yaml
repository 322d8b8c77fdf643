format: rcbf-gait-1
model:
  file: models/rabbit.yaml
  load_mass: 10
  load_position: 0.23999999999999999
  rotor_inertia: false
  femur_length: 0.40000000000000002
  tibia_length: 0.40000000000000002
phase:
  theta_plus: -0.25765293510254628
  theta_minus: 0.44867173623504408
bezier:
  degree: 5
  coefficients:
    q31: [-0.35270781274663099, -0.13823813609876512, 0.004813650532992265, 0.096275178485060842, 0.22536362108580035, 0.41869276743025052]
    q32: [0.41869276743025052, 0.43379316846438243, -0.015214300173565284, -0.83093744546406478, -0.76309918566407042, -0.35270781274663099]
    q41: [0.17480620037388825, 0.018871299953953563, 0, 7.1377348882751754e-17, 0, 0.044654382695306014]
    q42: [0.044654382695306014, 0.22451486936877463, 1.6373735567469314, 1.7999999999999998, 1.2198020236317746, 0.17480620037388825]
properties:
  dtheta_plus: 1.1621128719913418
  step_length: 0.54999999999999982
  step_height: -0.050000000000000003
  step_duration: 0.80482753995479839
  speed: 0.6833762175072805
  max_abs_torque: 20.199834801275806
  min_normal_force_mg: 0.65565992997172695
  max_friction_ratio: 0.50001110217794653
  swing_clearance_mid: 0.20710216687686742
  cost_of_transport: 0.14145982223210088
  torque_cost: 113.52236986461286
  zero_dynamics_eigenvalue: 0.49640778628206222
  impact_friction_ratio: 0.38855075167792136
  liftoff_velocity: 0.60456002355566163
provenance:
  command: rcbf gait library --clearance-floor 0.06 --descent-rate 0.1 --speed-min 0.3 --friction 0.5 --torso-max 0.6 --reach-r1 0.5 --step-first 0.3 --step-spacing 0.05 --step-count 8 --max-seconds 60 --height-min -0.2 --height-max 0.2 --height-spacing 0.05 --out gaits/heights_grid --loads 0,5,10,15,20 (load 10 kg) (step 0.55 m, height -0.05 m, degree 5, started from rabbit_0.55.yaml)
  rcbf_version: 0.1.0
  git: 1323ce1-dirty
  date: 2026-12-22T11:14:05Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 113.522
  max_constraint_violation: 7.25472e-06
  feasible: true
  evaluations: 630
  seconds: 0.101035
  nlopt_status: 3
  settings.step_length: 0.55
  settings.step_height: -0.05
  settings.stone_width: 0.05
  settings.corner_clearance: 0.02
  settings.speed: free
  settings.reach_R1: 0.5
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
  constraint.periodicity: 5.85004e-07
  constraint.eigenvalue: -0.403592
  constraint.phase_velocity: -7.94618
  constraint.torque_q31: -0.993926
  constraint.torque_q32: -0.996193
  constraint.torque_q41: -0.999074
  constraint.torque_q42: -0.981865
  constraint.normal_force: -0.45566
  constraint.friction+: 7.25472e-06
  constraint.friction-: -0.314077
  constraint.torso: -0.907727
  constraint.reach: -0.4
  constraint.clearance: 1.15412e-06
  constraint.corner_previous_front: -0.765482
  constraint.corner_current_front: -2.97142
  constraint.clearance_mid: -3.14204
  constraint.swing_descent: -2.31145
  constraint.impact_friction+: -0.828228
  constraint.impact_friction-: -0.103883
  constraint.liftoff: -0.310597
  constraint.speed_min: -1.27792
