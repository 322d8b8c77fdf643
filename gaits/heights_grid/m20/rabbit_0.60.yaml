format: rcbf-gait-1
model:
  file: models/rabbit.yaml
  load_mass: 20
  load_position: 0.23999999999999999
  rotor_inertia: false
  femur_length: 0.40000000000000002
  tibia_length: 0.40000000000000002
phase:
  theta_plus: -0.37995732645621977
  theta_minus: 0.39328046815893963
bezier:
  degree: 5
  coefficients:
    q31: [-0.81531730096074051, -0.87170640228167029, -0.39599257075504152, 0.26520835840775708, -0.36335090303251194, 0.01125492566728814]
    q32: [0.01125492566728814, 0.17065036392395355, 0.15937717321623551, 0.044642764862000472, -1.2916142702144806, -0.81531730096074051]
    q41: [0.25598703209711082, 0.42590506312118076, 0, 0, 0.37750144813830405, 0.14931816807137238]
    q42: [0.14931816807137238, -0.17102931654324854, 0.77867884486465655, 1.0337586133596999, 1.3313422017643817, 0.25598703209711082]
properties:
  dtheta_plus: 1.012784713213067
  step_length: 0.60000000000000009
  step_duration: 1.1476390984381315
  speed: 0.52281244235802382
  max_abs_torque: 105.59219903139515
  min_normal_force_mg: 0.44865507182000325
  max_friction_ratio: 0.50000001917996406
  swing_clearance_mid: 0.12601230761577914
  cost_of_transport: 0.23738301919985128
  torque_cost: 1470.1282692172638
  zero_dynamics_eigenvalue: 0.54520653222360027
  impact_friction_ratio: 0.48524716668738793
  liftoff_velocity: 0.43833059792048956
provenance:
  command: rcbf gait library --clearance-floor 0.06 --descent-rate 0.1 --speed-min 0.3 --friction 0.5 --torso-max 0.6 --reach-r1 0.5 --step-first 0.35 --step-spacing 0.05 --step-count 7 --max-seconds 60 --height-min -0.2 --height-max 0.2 --height-spacing 0.05 --out gaits/heights_grid/m20 --fallback gaits/heights_grid/m15 (step 0.6 m, degree 5, started from rabbit_0.55.yaml)
  rcbf_version: 0.1.0
  git: 62c4aaf-dirty
  date: 2026-12-22T10:58:59Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 1470.13
  max_constraint_violation: 8.67502e-07
  feasible: true
  evaluations: 1632
  seconds: 0.272559
  nlopt_status: 3
  settings.step_length: 0.6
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
  constraint.periodicity: -8.67502e-07
  constraint.eigenvalue: -0.354793
  constraint.phase_velocity: -3.30015
  constraint.torque_q31: -0.862392
  constraint.torque_q32: -0.504456
  constraint.torque_q41: -0.98771
  constraint.torque_q42: -0.972487
  constraint.normal_force: -0.248654
  constraint.friction+: 1.00231e-07
  constraint.friction-: -0.394306
  constraint.torso: -0.419912
  constraint.reach: -0.4
  constraint.clearance: -0.008428
  constraint.clearance_mid: -1.52025
  constraint.swing_descent: -1.7652
  constraint.impact_friction+: -0.886401
  constraint.impact_friction-: -0.0132727
  constraint.liftoff: -0.226449
  constraint.speed_min: -0.742716
