format: rcbf-gait-1
model:
  file: models/rabbit.yaml
  load_mass: 20
  load_position: 0.23999999999999999
  rotor_inertia: false
  femur_length: 0.40000000000000002
  tibia_length: 0.40000000000000002
phase:
  theta_plus: -0.18115517848203258
  theta_minus: 0.29250301252551636
bezier:
  degree: 5
  coefficients:
    q31: [-0.19070261662913549, -0.0030072692934986212, -0.15863143312482522, 0.12611412524490243, -0.13844039559815846, -0.10945536314051393]
    q32: [-0.10945536314051393, -0.12789975488980837, -0.97412162296210858, -1.0312022595881689, -0.54695293736246509, -0.19070261662913549]
    q41: [0.14412092734890564, -0.091358154540462755, 2.1836637593210808e-20, 0.28369622691457741, 0.74196871059877234, 0.92894280238676041]
    q42: [0.92894280238676041, 1.0769109474646035, 1.6527485328331231, 1.8, 0.65369592487045314, 0.14412092734890564]
properties:
  dtheta_plus: 0.63461495810114543
  step_length: 0.34999999999999987
  step_height: -0.10000000000000001
  step_duration: 1.1666665009103809
  speed: 0.30000004262305086
  max_abs_torque: 75.21999081554452
  min_normal_force_mg: 1.1610391006728715
  max_friction_ratio: 0.35552385155405347
  swing_clearance_mid: 0.17879796700636513
  cost_of_transport: 0.53464967887688719
  torque_cost: 3408.9520760602531
  zero_dynamics_eigenvalue: 0.47522762299617788
  impact_friction_ratio: 0.11472179537447175
  liftoff_velocity: 0.41695306725963699
provenance:
  command: rcbf gait library --clearance-floor 0.06 --descent-rate 0.1 --speed-min 0.3 --friction 0.5 --torso-max 0.6 --reach-r1 0.5 --touchdown-forward 0 --contact-pull-mass 200 --step-first 0.3 --step-spacing 0.05 --step-count 8 --max-seconds 60 --height-min -0.2 --height-max 0.2 --height-spacing 0.05 --out gaits/heights_grid_pull --loads 0,5,10,15,20 (load 20 kg) (step 0.35 m, height -0.1 m, degree 5, started from rabbit_0.35_-0.05.yaml)
  rcbf_version: 0.1.0
  git: 36f80cc-dirty
  date: 2026-12-22T13:44:00Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 3408.95
  max_constraint_violation: 2.38071e-06
  feasible: true
  evaluations: 2703
  seconds: 0.439675
  nlopt_status: 3
  settings.step_length: 0.35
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
  constraint.periodicity: -1.64751e-06
  constraint.eigenvalue: -0.424772
  constraint.phase_velocity: -0.0624689
  constraint.torque_q31: -0.935396
  constraint.torque_q32: -0.961947
  constraint.torque_q41: -0.751318
  constraint.torque_q42: -0.997746
  constraint.normal_force: -0.961834
  constraint.friction+: -0.185899
  constraint.friction-: -0.596102
  constraint.torso: -0.895812
  constraint.contact_pull: 2.38071e-06
  constraint.reach: -0.4
  constraint.clearance: 4.16334e-14
  constraint.corner_previous_front: 1.84847e-11
  constraint.corner_current_front: -3.29661
  constraint.clearance_mid: -2.57596
  constraint.swing_descent: -7.09129
  constraint.touchdown_forward: -1.00114e-11
  constraint.impact_friction+: -0.610716
  constraint.impact_friction-: -0.382768
  constraint.liftoff: -0.314343
  constraint.speed_min: -7.64031e-06
