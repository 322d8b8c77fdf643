format: rcbf-gait-1
model:
  file: models/rabbit.yaml
  load_mass: 5
  load_position: 0.23999999999999999
  rotor_inertia: false
  femur_length: 0.40000000000000002
  tibia_length: 0.40000000000000002
phase:
  theta_plus: -0.4771535300775393
  theta_minus: 0.42162408565690734
bezier:
  degree: 5
  coefficients:
    q31: [-1.3414515909500198, -1.703108547002153, -1.1381902541967408, 0.72156963890137304, -0.47588884342606086, -0.045284860807483396]
    q32: [-0.045284860807483396, 0.34108621323396199, 0.068210429180807497, -0.96451542310826766, -1.5, -1.3414515909500198]
    q41: [0.98159402876215818, 1.3387453105998735, 0, 4.0763460586613204e-21, 1.2343730348357891, 0.1868157999459788]
    q42: [0.1868157999459788, -0.97790101233046101, 1.7999999999999998, 1.5242394252418161, 1.8, 0.98159402876215818]
properties:
  dtheta_plus: 1.1393358159246501
  step_length: 0.65000000000000002
  step_height: 0.10000000000000001
  step_duration: 1.2244323661399712
  speed: 0.53085823110763408
  max_abs_torque: 130.01925247043218
  min_normal_force_mg: 0.2000000255457268
  max_friction_ratio: 0.48238150269309138
  swing_clearance_mid: 0.16441448530643157
  cost_of_transport: 0.49792613612794046
  torque_cost: 4869.7178357948596
  zero_dynamics_eigenvalue: 0.53402382469015741
  impact_friction_ratio: 0.36074238651009227
  liftoff_velocity: 0.083487112403019231
provenance:
  command: rcbf gait library --clearance-floor 0.06 --descent-rate 0.1 --speed-min 0.3 --friction 0.5 --torso-max 0.6 --reach-r1 0.5 --step-first 0.3 --step-spacing 0.05 --step-count 8 --max-seconds 60 --height-min -0.2 --height-max 0.2 --height-spacing 0.05 --out gaits/heights_grid --loads 0,5,10,15,20 (load 5 kg) (step 0.65 m, height 0.1 m, degree 5, started from rabbit_0.65_+0.05.yaml)
  rcbf_version: 0.1.0
  git: 1323ce1-dirty
  date: 2026-12-22T11:14:29Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 4869.71
  max_constraint_violation: 1.87771e-06
  feasible: true
  evaluations: 5223
  seconds: 0.845406
  nlopt_status: 3
  settings.step_length: 0.65
  settings.step_height: 0.1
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
  constraint.periodicity: -1.87771e-06
  constraint.eigenvalue: -0.365976
  constraint.phase_velocity: -3.9899
  constraint.torque_q31: -0.802375
  constraint.torque_q32: -0.829817
  constraint.torque_q41: -0.248662
  constraint.torque_q42: -0.914562
  constraint.normal_force: 1.76532e-06
  constraint.friction+: -0.191566
  constraint.friction-: -0.00843209
  constraint.torso: 3.725e-11
  constraint.reach: -0.4
  constraint.clearance: -6.64388e-11
  constraint.corner_current_back: -2.94987
  constraint.corner_target_near: 9.66283e-12
  constraint.clearance_mid: -2.28829
  constraint.swing_descent: -8.30227
  constraint.impact_friction+: -0.80967
  constraint.impact_friction-: -0.130995
  constraint.liftoff: -0.064592
  constraint.speed_min: -0.769564
