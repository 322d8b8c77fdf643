format: rcbf-gait-1
model:
  file: models/rabbit.yaml
  load_mass: 0
  rotor_inertia: false
  femur_length: 0.40000000000000002
  tibia_length: 0.40000000000000002
phase:
  theta_plus: -0.095257250660167839
  theta_minus: 0.49976789021411966
bezier:
  degree: 5
  coefficients:
    q31: [0.0040307073054373366, 0.2176486129879763, 0.15140513919507964, 0.35255867594653278, 0.1658720554548776, 0.11771516927683098]
    q32: [0.11771516927683098, 0.0046962770328429215, -0.4973157016167703, -0.25760236216402599, -0.22744773230811019, 0.0040307073054373366]
    q41: [0.1637281084278237, -0.15847240926842593, 5.5248502361618152e-17, 0.38311961907472769, 0.84318210628792833, 1.1264094662336115]
    q42: [1.1264094662336115, 1.4209308903005706, 1.8, 1.8, 1.0843575907047833, 0.1637281084278237]
properties:
  dtheta_plus: 0.67311498870867281
  step_length: 0.40000000000000008
  step_height: -0.20000000000000001
  step_duration: 0.68511744763193494
  speed: 0.58384150247899058
  max_abs_torque: 28.668276213976938
  min_normal_force_mg: 0.19988762458651063
  max_friction_ratio: 0.24334994755236003
  swing_clearance_mid: 0.24339318937623389
  cost_of_transport: 0.32044072865593504
  torque_cost: 264.77961871662842
  zero_dynamics_eigenvalue: 0.21725163184527807
  impact_friction_ratio: 0.18350722069214775
  liftoff_velocity: 0.60732647671523388
provenance:
  command: rcbf gait library --clearance-floor 0.06 --descent-rate 0.1 --speed-min 0.3 --friction 0.5 --torso-max 0.6 --reach-r1 0.5 --step-first 0.3 --step-spacing 0.05 --step-count 8 --max-seconds 60 --height-min -0.2 --height-max 0.2 --height-spacing 0.05 --out gaits/heights_grid --loads 0,5,10,15,20 (load 0 kg) (step 0.4 m, height -0.2 m, degree 5, started from rabbit_0.40_-0.15.yaml)
  rcbf_version: 0.1.0
  git: 1323ce1-dirty
  date: 2026-12-22T11:14:59Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 264.78
  max_constraint_violation: 3.10679e-06
  feasible: true
  evaluations: 732
  seconds: 0.11903
  nlopt_status: 3
  settings.step_length: 0.4
  settings.step_height: -0.2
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
  constraint.periodicity: 7.68549e-07
  constraint.eigenvalue: -0.682748
  constraint.phase_velocity: -6.06537
  constraint.torque_q31: -0.994826
  constraint.torque_q32: -0.995004
  constraint.torque_q41: -0.989508
  constraint.torque_q42: -0.963472
  constraint.normal_force: 3.10679e-06
  constraint.friction+: -0.0934969
  constraint.friction-: -0.093703
  constraint.torso: -0.661522
  constraint.reach: -0.4
  constraint.clearance: 2.89215e-07
  constraint.corner_previous_front: -0.12729
  constraint.corner_current_front: -3.37531
  constraint.clearance_mid: -3.86786
  constraint.swing_descent: -7.92611
  constraint.impact_friction+: -0.672281
  constraint.impact_friction-: -0.311295
  constraint.liftoff: -0.269225
  constraint.speed_min: -0.946137
