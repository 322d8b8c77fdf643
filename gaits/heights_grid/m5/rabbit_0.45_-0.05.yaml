format: rcbf-gait-1
model:
  file: models/rabbit.yaml
  load_mass: 5
  load_position: 0.23999999999999999
  rotor_inertia: false
  femur_length: 0.40000000000000002
  tibia_length: 0.40000000000000002
phase:
  theta_plus: -0.18767913157935145
  theta_minus: 0.38983961525365352
bezier:
  degree: 5
  coefficients:
    q31: [-0.20242404692017765, 0.026977430131962854, 0.11131820629760789, 0.12533969601406464, 0.29479727143486639, 0.32327108088398782]
    q32: [0.32327108088398782, 0.22775638698404896, -0.2125342496720822, -0.79499837418053687, -0.52209761853818271, -0.20242404692017765]
    q41: [0.16684620424082228, -0.036088155415797601, 2.7081231510496084e-18, 7.9970233434850614e-18, 0.014787320055039958, 0.27049344229850125]
    q42: [0.27049344229850125, 0.66913745537253777, 1.8, 1.8, 1.0623614143829354, 0.16684620424082228]
properties:
  dtheta_plus: 1.0979662901358174
  step_length: 0.45000000000000007
  step_height: -0.050000000000000003
  step_duration: 0.62792245787524359
  speed: 0.71664899758913647
  max_abs_torque: 12.369838840398625
  min_normal_force_mg: 0.31582441850992315
  max_friction_ratio: 0.50002457004061884
  swing_clearance_mid: 0.21648532778492052
  cost_of_transport: 0.12022697715605905
  torque_cost: 60.975803429121896
  zero_dynamics_eigenvalue: 0.4990715309212444
  impact_friction_ratio: 0.33405366657999386
  liftoff_velocity: 0.6772063806584887
provenance:
  command: rcbf gait library --clearance-floor 0.06 --descent-rate 0.1 --speed-min 0.3 --friction 0.5 --torso-max 0.6 --reach-r1 0.5 --step-first 0.3 --step-spacing 0.05 --step-count 8 --max-seconds 60 --height-min -0.2 --height-max 0.2 --height-spacing 0.05 --out gaits/heights_grid --loads 0,5,10,15,20 (load 5 kg) (step 0.45 m, height -0.05 m, degree 5, started from rabbit_0.45.yaml)
  rcbf_version: 0.1.0
  git: 1323ce1-dirty
  date: 2026-12-22T11:14:20Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 60.9758
  max_constraint_violation: 7.71715e-06
  feasible: true
  evaluations: 715
  seconds: 0.114707
  nlopt_status: 3
  settings.step_length: 0.45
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
  constraint.periodicity: 5.28482e-07
  constraint.eigenvalue: -0.400928
  constraint.phase_velocity: -10.6127
  constraint.torque_q31: -0.997292
  constraint.torque_q32: -0.997986
  constraint.torque_q41: -0.99932
  constraint.torque_q42: -0.993199
  constraint.normal_force: -0.115825
  constraint.friction+: 7.71715e-06
  constraint.friction-: -0.315832
  constraint.torso: -0.880408
  constraint.reach: -0.4
  constraint.clearance: 8.22114e-07
  constraint.corner_previous_front: -0.528985
  constraint.corner_current_front: -3.06568
  constraint.clearance_mid: -3.32971
  constraint.swing_descent: -3.48059
  constraint.impact_friction+: -0.791082
  constraint.impact_friction-: -0.157396
  constraint.liftoff: -0.390268
  constraint.speed_min: -1.38883
