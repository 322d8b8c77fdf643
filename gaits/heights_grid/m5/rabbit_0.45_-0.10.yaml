format: rcbf-gait-1
model:
  file: models/rabbit.yaml
  load_mass: 5
  load_position: 0.23999999999999999
  rotor_inertia: false
  femur_length: 0.40000000000000002
  tibia_length: 0.40000000000000002
phase:
  theta_plus: -0.14877789947234513
  theta_minus: 0.44851508601078993
bezier:
  degree: 5
  coefficients:
    q31: [-0.15468468977707972, 0.063352808701915092, 0.11260442890081358, 0.1836187385817909, 0.20042310420634254, 0.21445514403724442]
    q32: [0.21445514403724442, 0.10709193711684795, -0.33174609422271362, -0.75088341891346777, -0.43972769492662761, -0.15468468977707972]
    q41: [0.13800986169341994, -0.047752824990925646, 1.1594208588795634e-18, 0, 0.31736170121392709, 0.59431616503104179]
    q42: [0.59431616503104179, 0.99835675910951838, 1.8, 1.8, 0.97104193638325031, 0.13800986169341994]
properties:
  dtheta_plus: 1.0054712409409265
  step_length: 0.4499999999999999
  step_height: -0.10000000000000001
  step_duration: 0.60307295440227882
  speed: 0.7461783797716588
  max_abs_torque: 14.00705116760143
  min_normal_force_mg: 0.19258252509397436
  max_friction_ratio: 0.3951647505664565
  swing_clearance_mid: 0.22383013465112422
  cost_of_transport: 0.14675227838338153
  torque_cost: 74.527319157447877
  zero_dynamics_eigenvalue: 0.35841050420668041
  impact_friction_ratio: 0.2513470451705791
  liftoff_velocity: 0.76886709304529932
provenance:
  command: rcbf gait library --clearance-floor 0.06 --descent-rate 0.1 --speed-min 0.3 --friction 0.5 --torso-max 0.6 --reach-r1 0.5 --step-first 0.3 --step-spacing 0.05 --step-count 8 --max-seconds 60 --height-min -0.2 --height-max 0.2 --height-spacing 0.05 --out gaits/heights_grid --loads 0,5,10,15,20 (load 5 kg) (step 0.45 m, height -0.1 m, degree 5, started from rabbit_0.45_-0.05.yaml)
  rcbf_version: 0.1.0
  git: 1323ce1-dirty
  date: 2026-12-22T11:14:20Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 74.5271
  max_constraint_violation: 6.0882e-06
  feasible: true
  evaluations: 596
  seconds: 0.0955199
  nlopt_status: 3
  settings.step_length: 0.45
  settings.step_height: -0.1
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
  constraint.periodicity: -5.53369e-06
  constraint.eigenvalue: -0.541589
  constraint.phase_velocity: -11.9598
  constraint.torque_q31: -0.998149
  constraint.torque_q32: -0.992001
  constraint.torque_q41: -0.997706
  constraint.torque_q42: -0.99128
  constraint.normal_force: 6.0882e-06
  constraint.friction+: -0.0294637
  constraint.friction-: -0.157275
  constraint.torso: -0.89427
  constraint.reach: -0.4
  constraint.clearance: -3.51557e-07
  constraint.corner_previous_front: -0.260174
  constraint.corner_current_front: -3.23911
  constraint.clearance_mid: -3.4766
  constraint.swing_descent: -5.0365
  constraint.impact_friction+: -0.728682
  constraint.impact_friction-: -0.241152
  constraint.liftoff: -0.377551
  constraint.speed_min: -1.48727
