format: rcbf-gait-1
model:
  file: models/rabbit.yaml
  load_mass: 10
  load_position: 0.23999999999999999
  rotor_inertia: false
  femur_length: 0.40000000000000002
  tibia_length: 0.40000000000000002
phase:
  theta_plus: -0.3598900397248998
  theta_minus: 0.29269856745786116
bezier:
  degree: 5
  coefficients:
    q31: [-1.0167987441773132, -1.2056729374263571, -0.51567150166340081, 0.43920512951315421, -0.13519674254121547, -0.095747574804869118]
    q32: [-0.095747574804869118, -0.31066005036514044, -0.28912970279047268, -0.72111886044213735, -1.5, -1.0167987441773132]
    q41: [0.59708471466744772, 0.73648360476843666, 1.5714155237461781e-19, 1.3723369519304821e-16, 2.4269865631088023e-19, 0.060159590288081433]
    q42: [0.060159590288081433, 0.22317114510869018, 1.7999999999999992, 1.8, 1.8, 0.59708471466744772]
properties:
  dtheta_plus: 0.75892362021361992
  step_length: 0.49999999999999989
  step_height: 0.050000000000000003
  step_duration: 1.270241469461147
  speed: 0.39362594594877021
  max_abs_torque: 54.679473770914377
  min_normal_force_mg: 0.81406152413644783
  max_friction_ratio: 0.4262740076595638
  swing_clearance_mid: 0.22268649688479342
  cost_of_transport: 0.30118738407261103
  torque_cost: 1845.9401304346093
  zero_dynamics_eigenvalue: 0.51401582268165658
  impact_friction_ratio: 0.29054752045052384
  liftoff_velocity: 0.2820318223772566
provenance:
  command: rcbf gait library --clearance-floor 0.06 --descent-rate 0.1 --speed-min 0.3 --friction 0.5 --torso-max 0.6 --step-first 0.3 --step-spacing 0.05 --step-count 8 --max-seconds 60 --height-min -0.2 --height-max 0.2 --height-spacing 0.05 --out gaits/heights_grid/m10 (step 0.5 m, height 0.05 m, degree 5, started from rabbit_0.50.yaml)
  rcbf_version: 0.1.0
  git: 5f7d850-dirty
  date: 2026-12-22T10:32:58Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 1845.94
  max_constraint_violation: 2.68278e-06
  feasible: true
  evaluations: 665
  seconds: 0.156366
  nlopt_status: 3
  settings.step_length: 0.5
  settings.step_height: 0.05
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
  constraint.periodicity: -2.68278e-06
  constraint.eigenvalue: -0.385984
  constraint.phase_velocity: -1.27366
  constraint.torque_q31: -0.86723
  constraint.torque_q32: -0.967235
  constraint.torque_q41: -0.917537
  constraint.torque_q42: -0.981895
  constraint.normal_force: -0.614061
  constraint.friction+: -0.060017
  constraint.friction-: -0.367905
  constraint.torso: -0.259361
  constraint.clearance: -7.5205e-09
  constraint.corner_current_back: -4.29096
  constraint.corner_target_near: -1.8139e-09
  constraint.clearance_mid: -3.45373
  constraint.swing_descent: -10.3275
  constraint.impact_friction+: -0.759154
  constraint.impact_friction-: -0.201135
  constraint.liftoff: -0.238879
  constraint.speed_min: -0.312116
