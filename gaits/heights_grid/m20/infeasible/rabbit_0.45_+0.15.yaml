format: rcbf-gait-1
model:
  file: models/rabbit.yaml
  load_mass: 20
  load_position: 0.23999999999999999
  rotor_inertia: false
  femur_length: 0.40000000000000002
  tibia_length: 0.40000000000000002
phase:
  theta_plus: -0.36807919911946108
  theta_minus: 0.27049813974662296
bezier:
  degree: 5
  coefficients:
    q31: [-1.1557206520255214, -1.9246494550300868, -1.0387541503197699, 0.71065405057297037, 0.59762922807783003, -0.029567044921316787]
    q32: [-0.029567044921316787, -0.81290815656717719, 1.5, -1.5, -1.5, -1.1557206520255214]
    q41: [1.2000012, 1.4371811080490069, 1.2768290810613976e-11, 2.9573686943784594e-08, 0, 0.22484866352375868]
    q42: [0.22484866352375868, 0.48599312828485053, 1.7999999999911245, 1.8, 1.8, 1.2000012]
properties:
  dtheta_plus: 0.41647642143774732
  step_length: 0.44999999999999996
  step_height: 0.14999999999999999
  step_duration: 363990.10839388927
  speed: 1.2362973323248545e-06
  max_abs_torque: 141.02672222707417
  min_normal_force_mg: 1.2740575449988962
  max_friction_ratio: 0.35020692048681229
  swing_clearance_mid: 0.29267570424389644
  cost_of_transport: 1.3218389103682195
  torque_cost: 2965357445.6816635
  zero_dynamics_eigenvalue: 0.50988486032506697
  impact_friction_ratio: 0.40009806361969508
  liftoff_velocity: 0.059570647529955237
provenance:
  command: rcbf gait library --clearance-floor 0.06 --descent-rate 0.1 --speed-min 0.3 --friction 0.5 --torso-max 0.6 --step-first 0.35 --step-spacing 0.05 --step-count 7 --max-seconds 60 --height-min -0.2 --height-max 0.2 --height-spacing 0.05 --out gaits/heights_grid/m20 (step 0.45 m, height 0.15 m, degree 5, started from rabbit_0.45_+0.10.yaml)
  rcbf_version: 0.1.0
  git: 5f7d850-dirty
  date: 2026-12-22T10:33:46Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 22681.6
  max_constraint_violation: 0.0755391
  feasible: false
  evaluations: 1020
  seconds: 0.179942
  nlopt_status: 3
  settings.step_length: 0.45
  settings.step_height: 0.15
  settings.stone_width: 0.05
  settings.corner_clearance: 0.02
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
  constraint.periodicity: -0.0755391
  constraint.eigenvalue: -0.390115
  constraint.phase_velocity: -1.31291
  constraint.torque_q31: 0.00322394
  constraint.torque_q32: -0.640632
  constraint.torque_q41: -2.6951e-06
  constraint.torque_q42: -0.973354
  constraint.normal_force: -0.777572
  constraint.friction+: -0.206703
  constraint.friction-: -0.139373
  constraint.torso: 0.0137273
  constraint.clearance: 0.0369789
  constraint.corner_current_back: -4.64302
  constraint.corner_target_near: -3.39165
  constraint.clearance_mid: -4.85351
  constraint.swing_descent: -24.5609
  constraint.impact_friction+: -0.0927535
  constraint.impact_friction-: -0.835692
  constraint.liftoff: -0.124173
  constraint.speed_min: 0.00733797
