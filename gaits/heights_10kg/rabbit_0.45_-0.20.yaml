format: rcbf-gait-1
model:
  file: models/rabbit.yaml
  load_mass: 10
  load_position: 0.23999999999999999
  rotor_inertia: false
  femur_length: 0.40000000000000002
  tibia_length: 0.40000000000000002
phase:
  theta_plus: -0.10589515677131298
  theta_minus: 0.5519171136195411
bezier:
  degree: 5
  coefficients:
    q31: [-0.046296779054411402, 0.17404871452881446, 0.0043640521336765431, 0.32765955371437688, 0.18273239288753773, 0.16519202410877296]
    q32: [0.16519202410877296, 0.038383014180875613, -0.71668350160329197, -0.35736059547138938, -0.32552995209071733, -0.046296779054411402]
    q41: [0.13176698497228601, -0.16215943089934426, 5.7639760108654986e-18, 0.28899548989668361, 0.74368324488410498, 1.0244139194276254]
    q42: [1.0244139194276254, 1.3659652428009574, 1.8, 1.8, 1.1500453768530063, 0.13176698497228601]
properties:
  dtheta_plus: 0.75279130034867292
  step_length: 0.45000000000000001
  step_height: -0.20000000000000001
  step_duration: 0.67743324944120764
  speed: 0.664272089347829
  max_abs_torque: 33.753167706947366
  min_normal_force_mg: 0.19907693146380459
  max_friction_ratio: 0.27300937615312293
  swing_clearance_mid: 0.24011202032634266
  cost_of_transport: 0.31728321472169768
  torque_cost: 269.77466218609942
  zero_dynamics_eigenvalue: 0.22863815712643859
  impact_friction_ratio: 0.17688981965704484
  liftoff_velocity: 0.64750028592150088
provenance:
  command: rcbf gait library --clearance-floor 0.06 --descent-rate 0.1 --friction 0.5 --torso-max 0.6 --step-first 0.3 --step-spacing 0.05 --step-count 8 --max-seconds 60 --height-min -0.2 --height-max 0.2 --height-spacing 0.05 --out /tmp/heights_t6 (step 0.45 m, height -0.2 m, degree 5, started from rabbit_0.45_-0.15.yaml)
  rcbf_version: 0.1.0
  git: e2a947f-dirty
  date: 2026-12-22T08:27:50Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 269.775
  max_constraint_violation: 2.53317e-06
  feasible: true
  evaluations: 683
  seconds: 0.171741
  nlopt_status: 3
  settings.step_length: 0.45
  settings.step_height: -0.2
  settings.stone_width: 0.05
  settings.corner_clearance: 0.02
  settings.speed: free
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
  constraint.periodicity: 5.43026e-07
  constraint.eigenvalue: -0.671362
  constraint.phase_velocity: -7.4011
  constraint.torque_q31: -0.993786
  constraint.torque_q32: -0.993088
  constraint.torque_q41: -0.98967
  constraint.torque_q42: -0.949366
  constraint.normal_force: 2.53317e-06
  constraint.friction+: -0.0942043
  constraint.friction-: -0.0751655
  constraint.torso: -0.782453
  constraint.clearance: 3.28766e-07
  constraint.corner_previous_front: -0.0611455
  constraint.corner_current_front: -3.81485
  constraint.clearance_mid: -3.80224
  constraint.swing_descent: -6.82672
  constraint.impact_friction+: -0.666542
  constraint.impact_friction-: -0.318171
  constraint.liftoff: -0.265491
