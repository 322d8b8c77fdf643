format: rcbf-gait-1
model:
  file: models/rabbit.yaml
  load_mass: 20
  load_position: 0.23999999999999999
  rotor_inertia: false
  femur_length: 0.40000000000000002
  tibia_length: 0.40000000000000002
phase:
  theta_plus: -0.32048524434602632
  theta_minus: 0.22215905334815375
bezier:
  degree: 5
  coefficients:
    q31: [-1.0943627242253584, -1.6645116779704576, -0.77402297873940196, 0.17380883422858628, 0.20655203495494415, -0.17879584031788726]
    q32: [-0.17879584031788726, -0.8210163823852088, 1.5, -1.4507922089853296, -1.4999970000014999, -1.0943627242253584]
    q41: [0.9420321111734401, 1.085990202896528, 0, 0, 4.6805320129598526e-18, 0.19618693874685803]
    q42: [0.19618693874685803, 0.46917844746865967, 1.8, 1.8, 1.8, 0.9420321111734401]
properties:
  dtheta_plus: 0.40456506487440758
  step_length: 0.40000000000000002
  step_height: 0.10000000000000001
  step_duration: 1.333332491990469
  speed: 0.30000018930226396
  max_abs_torque: 112.41081592672577
  min_normal_force_mg: 1.3026052560422099
  max_friction_ratio: 0.31628374593177233
  swing_clearance_mid: 0.3406631983468496
  cost_of_transport: 0.81163816783698728
  torque_cost: 10326.121715065974
  zero_dynamics_eigenvalue: 0.56497193249373567
  impact_friction_ratio: 0.20226593872300352
  liftoff_velocity: 0.10332281575365662
provenance:
  command: rcbf gait library --clearance-floor 0.06 --descent-rate 0.1 --speed-min 0.3 --friction 0.5 --torso-max 0.6 --reach-r1 0.5 --step-first 0.3 --step-spacing 0.05 --step-count 8 --max-seconds 60 --height-min -0.2 --height-max 0.2 --height-spacing 0.05 --out gaits/heights_grid --loads 0,5,10,15,20 (load 20 kg) (step 0.4 m, height 0.1 m, degree 5, started from rabbit_0.40_+0.05.yaml)
  rcbf_version: 0.1.0
  git: 1323ce1-dirty
  date: 2026-12-22T11:15:20Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 10326.1
  max_constraint_violation: 3.93478e-06
  feasible: true
  evaluations: 4760
  seconds: 0.772545
  nlopt_status: 3
  settings.step_length: 0.4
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
  constraint.periodicity: 3.05989e-07
  constraint.eigenvalue: -0.335028
  constraint.phase_velocity: -1.79665
  constraint.torque_q31: -0.797535
  constraint.torque_q32: -0.816116
  constraint.torque_q41: -0.438392
  constraint.torque_q42: -0.974058
  constraint.normal_force: -1.10261
  constraint.friction+: -0.504693
  constraint.friction-: -0.357413
  constraint.torso: -2.88693e-07
  constraint.reach: -1.06096e-05
  constraint.clearance: 3.22049e-07
  constraint.corner_current_back: -4.6444
  constraint.corner_target_near: -2.31935
  constraint.clearance_mid: -5.81326
  constraint.swing_descent: -22.7708
  constraint.impact_friction+: -0.291824
  constraint.impact_friction-: -0.688327
  constraint.liftoff: -0.194429
  constraint.speed_min: 3.93478e-06
