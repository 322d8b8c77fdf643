format: rcbf-gait-1
model:
  file: models/rabbit.yaml
  load_mass: 0
  rotor_inertia: false
  femur_length: 0.40000000000000002
  tibia_length: 0.40000000000000002
phase:
  theta_plus: -0.39666116553081726
  theta_minus: 0.28490050995601646
bezier:
  degree: 5
  coefficients:
    q31: [-1.2071202848775433, -2.2920489049763977, -0.73099095377640655, 0.84085361696691174, 0.48435543259287711, -0.19519346187760669]
    q32: [-0.19519346187760669, -1.4180342426881405, -0.46460878817338619, -1.5, -1.4999985, -1.2071202848775433]
    q41: [0.9188960012251105, 1.0814540207770973, 8.919356578323106e-20, 2.2843772685789157e-07, 0, 0.25816570619890467]
    q42: [0.25816570619890467, 0.66178668362752924, 1.7999999999999998, 1.7068963683692828, 1.8, 0.9188960012251105]
properties:
  dtheta_plus: 0.44963040150000677
  step_length: 0.5
  step_height: 0.10000000000000001
  step_duration: 1.46382632076609
  speed: 0.34157057630875648
  max_abs_torque: 56.880698461427926
  min_normal_force_mg: 0.68084168225803865
  max_friction_ratio: 0.24389304534219006
  swing_clearance_mid: 0.22815685395568991
  cost_of_transport: 0.59719164344975428
  torque_cost: 3599.185308352186
  zero_dynamics_eigenvalue: 0.43734616382087904
  impact_friction_ratio: 0.17334859803316302
  liftoff_velocity: 0.1900922348781835
provenance:
  command: rcbf gait library --clearance-floor 0.06 --descent-rate 0.1 --step-first 0.3 --step-spacing 0.05 --step-count 8 --max-seconds 60 --height-min -0.2 --height-max 0.2 --height-spacing 0.05 --out gaits/heights (step 0.5 m, height 0.1 m, degree 5, started from rabbit_0.50_+0.05.yaml)
  rcbf_version: 0.1.0
  git: 90ac1b8-dirty
  date: 2026-12-22T07:15:54Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 3599.09
  max_constraint_violation: 6.21271e-06
  feasible: true
  evaluations: 3896
  seconds: 0.610913
  nlopt_status: 3
  settings.step_length: 0.5
  settings.step_height: 0.1
  settings.stone_width: 0.05
  settings.corner_clearance: 0.02
  settings.speed: free
  settings.degree: 5
  settings.torque_limit: 150
  settings.min_normal_fraction: 0.2
  settings.friction: 0.6
  settings.clearance_mid: 0.05
  settings.clearance_floor: 0.06
  settings.max_eigenvalue: 0.9
  settings.samples: 26
  settings.steps: 100
  settings.final_steps: 400
  settings.final_samples: 201
  constraint.periodicity: 6.21271e-06
  constraint.eigenvalue: -0.462654
  constraint.phase_velocity: -3.15375
  constraint.torque_q31: -0.857643
  constraint.torque_q32: -0.98643
  constraint.torque_q41: -0.92475
  constraint.torque_q42: -0.997517
  constraint.normal_force: -0.480842
  constraint.friction+: -0.396921
  constraint.friction-: -0.382031
  constraint.clearance: 1.42044e-06
  constraint.corner_current_back: -3.45135
  constraint.corner_target_near: -5.12646
  constraint.clearance_mid: -3.56314
  constraint.swing_descent: -23.6971
  constraint.impact_friction+: -0.420382
  constraint.impact_friction-: -0.761985
  constraint.liftoff: -0.28022
