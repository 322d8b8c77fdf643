format: rcbf-gait-1
model:
  file: models/rabbit.yaml
  load_mass: 5
  load_position: 0.23999999999999999
  rotor_inertia: false
  femur_length: 0.40000000000000002
  tibia_length: 0.40000000000000002
phase:
  theta_plus: -0.38524174174576964
  theta_minus: 0.2590276805379414
bezier:
  degree: 5
  coefficients:
    q31: [-1.2859688660040653, -1.9578479742548023, -0.92127411141560822, 0.31308728973597244, 0.29352033173713882, -0.21389024270046228]
    q32: [-0.21389024270046228, -0.93182682194853039, 1.5, -1.2258735134330914, -1.5, -1.2859688660040653]
    q41: [1.2000012, 1.5214300615488112, 0, 1.0896339432906401, 0, 0.34438279796021559]
    q42: [0.34438279796021559, 0.78150708752844378, 1.8, 1.8, 1.7999999988448965, 1.2000012]
properties:
  dtheta_plus: 0.46712646490216964
  step_length: 0.45000000000000007
  step_height: 0.14999999999999999
  step_duration: 414480.92270817381
  speed: 1.0856953247926308e-06
  max_abs_torque: 122.28493836553764
  min_normal_force_mg: 0.62750574137253834
  max_friction_ratio: 0.48813868609176742
  swing_clearance_mid: 0.284012049597756
  cost_of_transport: 1.0724223974865656
  torque_cost: 4105080461.4776387
  zero_dynamics_eigenvalue: 0.40938950554793518
  impact_friction_ratio: 0.23267637839355265
  liftoff_velocity: 0.079928914897720499
provenance:
  command: rcbf gait library --clearance-floor 0.06 --descent-rate 0.1 --speed-min 0.3 --friction 0.5 --torso-max 0.6 --reach-r1 0.5 --step-first 0.3 --step-spacing 0.05 --step-count 8 --max-seconds 60 --height-min -0.2 --height-max 0.2 --height-spacing 0.05 --out gaits/heights_grid --loads 0,5,10,15,20 (load 5 kg) (step 0.45 m, height 0.15 m, degree 5, started from rabbit_0.45_+0.10.yaml)
  rcbf_version: 0.1.0
  git: 1323ce1-dirty
  date: 2026-12-22T11:14:20Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 17812.8
  max_constraint_violation: 0.193362
  feasible: false
  evaluations: 1541
  seconds: 0.263401
  nlopt_status: 3
  settings.step_length: 0.45
  settings.step_height: 0.15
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
  constraint.periodicity: -0.193362
  constraint.eigenvalue: -0.49061
  constraint.phase_velocity: 0.0778556
  constraint.torque_q31: -0.0592971
  constraint.torque_q32: -0.595639
  constraint.torque_q41: 0.00622766
  constraint.torque_q42: -0.945436
  constraint.normal_force: -0.356269
  constraint.friction+: 0.00110909
  constraint.friction-: 0.0288075
  constraint.torso: 0.00270489
  constraint.reach: 4.42094e-07
  constraint.clearance: 0.0276117
  constraint.corner_current_back: -4.35529
  constraint.corner_target_near: -2.42718
  constraint.clearance_mid: -4.68024
  constraint.swing_descent: -19.8162
  constraint.impact_friction+: -0.260369
  constraint.impact_friction-: -0.713614
  constraint.liftoff: -0.131784
  constraint.speed_min: -0.0240294
