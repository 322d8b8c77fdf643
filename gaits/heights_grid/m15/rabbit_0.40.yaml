format: rcbf-gait-1
model:
  file: models/rabbit.yaml
  load_mass: 15
  load_position: 0.23999999999999999
  rotor_inertia: false
  femur_length: 0.40000000000000002
  tibia_length: 0.40000000000000002
phase:
  theta_plus: -0.23884226696961972
  theta_minus: 0.2685646429151623
bezier:
  degree: 5
  coefficients:
    q31: [-0.4423846530003806, -0.24586731470880108, -0.067560264280532328, 0.054756277776151038, 0.020856538481231309, 0.16984886965155577]
    q32: [0.16984886965155577, 0.21193215084418029, 0.31517162065366938, -0.78834700863732166, -0.84914573876370258, -0.4423846530003806]
    q41: [0.25147707388275747, 0.079698859360063962, 0, 3.4199696399221224e-17, 1.3701816713022376e-17, 0.041823848348448704]
    q42: [0.041823848348448704, 0.14777365879208826, 0.26718065765745802, 1.7999999999999996, 1.1702759007844479, 0.25147707388275747]
properties:
  dtheta_plus: 0.91411982797491709
  step_length: 0.40000000000000002
  step_duration: 0.93686957936424964
  speed: 0.42695377116571126
  max_abs_torque: 21.200608868761119
  min_normal_force_mg: 0.97946472737804924
  max_friction_ratio: 0.36085346279029701
  swing_clearance_mid: 0.091417662444698844
  cost_of_transport: 0.15760441720561727
  torque_cost: 224.12288947258622
  zero_dynamics_eigenvalue: 0.67890898452369408
  impact_friction_ratio: 0.34488179667346136
  liftoff_velocity: 0.41899414420495068
provenance:
  command: rcbf gait library --clearance-floor 0.06 --descent-rate 0.1 --speed-min 0.3 --friction 0.5 --torso-max 0.6 --step-first 0.35 --step-spacing 0.05 --step-count 7 --max-seconds 60 --height-min -0.2 --height-max 0.2 --height-spacing 0.05 --out gaits/heights_grid/m15 (step 0.4 m, degree 5, started from rabbit_0.45.yaml)
  rcbf_version: 0.1.0
  git: 5f7d850-dirty
  date: 2026-12-22T10:33:14Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 224.122
  max_constraint_violation: 3.04688e-06
  feasible: true
  evaluations: 682
  seconds: 0.162276
  nlopt_status: 3
  settings.step_length: 0.4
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
  constraint.periodicity: -3.04688e-06
  constraint.eigenvalue: -0.221091
  constraint.phase_velocity: -1.90421
  constraint.torque_q31: -0.980024
  constraint.torque_q32: -0.98368
  constraint.torque_q41: -0.994551
  constraint.torque_q42: -0.990639
  constraint.normal_force: -0.779463
  constraint.friction+: -0.136288
  constraint.friction-: -0.382183
  constraint.torso: -0.841288
  constraint.clearance: -3.91217e-07
  constraint.clearance_mid: -0.828353
  constraint.swing_descent: -3.32836
  constraint.impact_friction+: -0.798715
  constraint.impact_friction-: -0.146642
  constraint.liftoff: -0.322917
  constraint.speed_min: -0.423201
