format: rcbf-gait-1
model:
  file: models/rabbit.yaml
  load_mass: 10
  load_position: 0.23999999999999999
  rotor_inertia: false
  femur_length: 0.40000000000000002
  tibia_length: 0.40000000000000002
phase:
  theta_plus: -0.34691649875279856
  theta_minus: 0.26387255730419945
bezier:
  degree: 5
  coefficients:
    q31: [-1.1338594492849845, -1.7232394337983905, -0.74173089774375289, 0.36639838364109778, 0.24396288672863717, -0.13367235261059368]
    q32: [-0.13367235261059368, -0.76686559265224119, 1.0447955214707552, -1.5, -1.5, -1.1338594492849845]
    q41: [0.94690099564622654, 1.1185697324984969, 8.2651886806298525e-21, 0, 1.9585568953724313e-21, 0.16810491441144093]
    q42: [0.16810491441144093, 0.40927522912601189, 1.8, 1.7018141215031186, 1.8, 0.94690099564622654]
properties:
  dtheta_plus: 0.4996752739081517
  step_length: 0.44999999999999984
  step_height: 0.10000000000000001
  step_duration: 1.4142210711517453
  speed: 0.31819636206772017
  max_abs_torque: 98.319256317441017
  min_normal_force_mg: 1.0066447828789411
  max_friction_ratio: 0.35576692588894726
  swing_clearance_mid: 0.25976088360696187
  cost_of_transport: 0.63747425544036374
  torque_cost: 6299.408856703586
  zero_dynamics_eigenvalue: 0.51501129964917225
  impact_friction_ratio: 0.15681940933648464
  liftoff_velocity: 0.12868786073366295
provenance:
  command: rcbf gait library --clearance-floor 0.06 --descent-rate 0.1 --speed-min 0.3 --friction 0.5 --torso-max 0.6 --reach-r1 0.5 --step-first 0.3 --step-spacing 0.05 --step-count 8 --max-seconds 60 --height-min -0.2 --height-max 0.2 --height-spacing 0.05 --out gaits/heights_grid --loads 0,5,10,15,20 (load 10 kg) (step 0.45 m, height 0.1 m, degree 5, started from rabbit_0.45_+0.05.yaml)
  rcbf_version: 0.1.0
  git: 1323ce1-dirty
  date: 2026-12-22T11:14:00Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 6299.41
  max_constraint_violation: 2.19175e-06
  feasible: true
  evaluations: 5947
  seconds: 0.966918
  nlopt_status: 3
  settings.step_length: 0.45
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
  constraint.periodicity: 7.5806e-07
  constraint.eigenvalue: -0.384989
  constraint.phase_velocity: -0.681299
  constraint.torque_q31: -0.836918
  constraint.torque_q32: -0.823768
  constraint.torque_q41: -0.570371
  constraint.torque_q42: -0.974459
  constraint.normal_force: -0.806645
  constraint.friction+: -0.376344
  constraint.friction-: -0.236438
  constraint.torso: 2.19175e-06
  constraint.reach: 1.99307e-11
  constraint.clearance: -3.79171e-08
  constraint.corner_current_back: -4.32174
  constraint.corner_target_near: -2.70279
  constraint.clearance_mid: -4.19522
  constraint.swing_descent: -20.5451
  constraint.impact_friction+: -0.339037
  constraint.impact_friction-: -0.648889
  constraint.liftoff: -0.196597
  constraint.speed_min: -0.060637
