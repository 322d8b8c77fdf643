format: rcbf-gait-1
model:
  file: models/rabbit.yaml
  load_mass: 10
  load_position: 0.23999999999999999
  rotor_inertia: false
  femur_length: 0.40000000000000002
  tibia_length: 0.40000000000000002
phase:
  theta_plus: -0.40015215272595134
  theta_minus: 0.35125299254424081
bezier:
  degree: 5
  coefficients:
    q31: [-1.2188415610085903, -1.8771958709275496, -0.72919032553914465, 0.62420502640660003, 0.26604537941135298, -0.025871465381171688]
    q32: [-0.025871465381171688, -0.58352267562278604, 0.88916587304610106, -0.9372633735226148, -1.5, -1.2188415610085903]
    q41: [0.97891194928747849, 1.3364315653375893, 0, 4.1938057056438503e-22, 0, 0.09578204857302533]
    q42: [0.09578204857302533, 0.26518139467518759, 1.8, 1.4494040444803431, 1.8, 0.97891194928747849]
properties:
  dtheta_plus: 0.64392768299644709
  step_length: 0.55000000000000004
  step_height: 0.10000000000000001
  step_duration: 1.4399166776364223
  speed: 0.38196654608015768
  max_abs_torque: 105.16619414057897
  min_normal_force_mg: 0.87426860507106263
  max_friction_ratio: 0.39153544589384004
  swing_clearance_mid: 0.24595056776960147
  cost_of_transport: 0.57722014228565244
  torque_cost: 5987.2894284067279
  zero_dynamics_eigenvalue: 0.44350828797540404
  impact_friction_ratio: 0.034658050801834255
  liftoff_velocity: 0.10970718015075606
provenance:
  command: rcbf gait library --clearance-floor 0.06 --descent-rate 0.1 --speed-min 0.3 --friction 0.5 --torso-max 0.6 --reach-r1 0.5 --touchdown-forward 0 --contact-pull-mass 200 --step-first 0.3 --step-spacing 0.05 --step-count 8 --max-seconds 60 --height-min -0.2 --height-max 0.2 --height-spacing 0.05 --out gaits/heights_grid_pull --loads 0,5,10,15,20 (load 10 kg) (step 0.55 m, height 0.1 m, degree 5, started from rabbit_0.55_+0.05.yaml)
  rcbf_version: 0.1.0
  git: 36f80cc-dirty
  date: 2026-12-22T13:41:20Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 5987.29
  max_constraint_violation: 2.22342e-06
  feasible: true
  evaluations: 3752
  seconds: 1.00964
  nlopt_status: 3
  settings.step_length: 0.55
  settings.step_height: 0.1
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
  constraint.periodicity: 3.50382e-07
  constraint.eigenvalue: -0.456492
  constraint.phase_velocity: -1.02699
  constraint.torque_q31: -0.817534
  constraint.torque_q32: -0.822695
  constraint.torque_q41: -0.508448
  constraint.torque_q42: -0.974603
  constraint.normal_force: -0.674269
  constraint.friction+: -0.287438
  constraint.friction-: -0.189123
  constraint.torso: 2.22342e-06
  constraint.contact_pull: -0.461812
  constraint.reach: -0.4
  constraint.clearance: -3.56577e-08
  constraint.corner_current_back: -3.82528
  constraint.corner_target_near: -1.53953
  constraint.clearance_mid: -3.91901
  constraint.swing_descent: -16.176
  constraint.touchdown_forward: -6.11178e-13
  constraint.impact_friction+: -0.465063
  constraint.impact_friction-: -0.534337
  constraint.liftoff: -0.123325
  constraint.speed_min: -0.273214
