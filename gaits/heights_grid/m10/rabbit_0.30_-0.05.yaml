format: rcbf-gait-1
model:
  file: models/rabbit.yaml
  load_mass: 10
  load_position: 0.23999999999999999
  rotor_inertia: false
  femur_length: 0.40000000000000002
  tibia_length: 0.40000000000000002
phase:
  theta_plus: -0.12110451729089453
  theta_minus: 0.26771728809883927
bezier:
  degree: 5
  coefficients:
    q31: [-0.14703677683240488, 0.049813143093210832, 0.06979675469433895, 0.04566890628365864, 0.086601256547471139, 0.035147370969768534]
    q32: [0.035147370969768534, -0.10394915560060272, -0.48902404229952012, -0.81272896372068582, -0.41032790084002169, -0.14703677683240488]
    q41: [0.1396507049574211, -0.069744405847405211, 0, 0, 0.23296052734878694, 0.55292602013254188]
    q42: [0.55292602013254188, 0.98448135001881465, 1.8, 1.7001853142663017, 0.8382831713704707, 0.1396507049574211]
properties:
  dtheta_plus: 0.75933949043254512
  step_length: 0.30000000000000004
  step_height: -0.050000000000000003
  step_duration: 0.56702870433308594
  speed: 0.52907374478131008
  max_abs_torque: 14.085379687457639
  min_normal_force_mg: 0.19476490908183955
  max_friction_ratio: 0.31049605302713634
  swing_clearance_mid: 0.19867190674682128
  cost_of_transport: 0.14624558349842587
  torque_cost: 62.476358927856147
  zero_dynamics_eigenvalue: 0.46995209001430455
  impact_friction_ratio: 0.19955842703703439
  liftoff_velocity: 0.697388953423557
provenance:
  command: rcbf gait library --clearance-floor 0.06 --descent-rate 0.1 --speed-min 0.3 --friction 0.5 --torso-max 0.6 --reach-r1 0.5 --step-first 0.3 --step-spacing 0.05 --step-count 8 --max-seconds 60 --height-min -0.2 --height-max 0.2 --height-spacing 0.05 --out gaits/heights_grid --loads 0,5,10,15,20 (load 10 kg) (step 0.3 m, height -0.05 m, degree 5, started from rabbit_0.30.yaml)
  rcbf_version: 0.1.0
  git: 1323ce1-dirty
  date: 2026-12-22T11:13:53Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 62.4764
  max_constraint_violation: 5.99785e-06
  feasible: true
  evaluations: 1122
  seconds: 0.179263
  nlopt_status: 3
  settings.step_length: 0.3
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
  constraint.periodicity: 2.29933e-07
  constraint.eigenvalue: -0.430048
  constraint.phase_velocity: -5.45906
  constraint.torque_q31: -0.999231
  constraint.torque_q32: -0.991182
  constraint.torque_q41: -0.998926
  constraint.torque_q42: -0.996911
  constraint.normal_force: 5.99785e-06
  constraint.friction+: -0.0410792
  constraint.friction-: -0.156838
  constraint.torso: -0.921488
  constraint.reach: -0.4
  constraint.clearance: -2.20561e-08
  constraint.corner_previous_front: -0.568626
  constraint.corner_current_front: -2.58232
  constraint.clearance_mid: -2.97344
  constraint.swing_descent: -6.40909
  constraint.impact_friction+: -0.686032
  constraint.impact_friction-: -0.294632
  constraint.liftoff: -0.525958
  constraint.speed_min: -0.763579
