format: rcbf-gait-1
model:
  file: models/rabbit.yaml
  load_mass: 10
  load_position: 0.23999999999999999
  rotor_inertia: false
  femur_length: 0.40000000000000002
  tibia_length: 0.40000000000000002
phase:
  theta_plus: -0.26836375880558061
  theta_minus: 0.58018491811282447
bezier:
  degree: 5
  coefficients:
    q31: [-0.36909390767347744, -0.20499343420346636, 0.038167820722722463, 0.13923456032397849, 0.31342052221060462, 0.54563430494249243]
    q32: [0.54563430494249243, 0.46879589145845491, -0.0040420695085919521, -0.80692581932231844, -0.80235740582075255, -0.36909390767347744]
    q41: [0.15512748435294588, 0.022841163411113197, 0, 8.1513474525188746e-17, 0, 0.022768412957816245]
    q42: [0.022768412957816245, 0.27768990806447935, 1.8, 1.8, 1.3302957955974606, 0.15512748435294588]
properties:
  dtheta_plus: 1.1407010246996805
  step_length: 0.64999999999999991
  step_height: -0.10000000000000001
  step_duration: 0.83133866089533537
  speed: 0.78187149302062131
  max_abs_torque: 24.311251110243827
  min_normal_force_mg: 0.41680369482507373
  max_friction_ratio: 0.50001895673375796
  swing_clearance_mid: 0.23902772813757076
  cost_of_transport: 0.1656319766141055
  torque_cost: 154.40347327728165
  zero_dynamics_eigenvalue: 0.37390155298083427
  impact_friction_ratio: 0.38465635130104303
  liftoff_velocity: 0.63503547702499719
provenance:
  command: rcbf gait library --clearance-floor 0.06 --descent-rate 0.1 --friction 0.5 --torso-max 0.6 --step-first 0.3 --step-spacing 0.05 --step-count 8 --max-seconds 60 --height-min -0.2 --height-max 0.2 --height-spacing 0.05 --out /tmp/heights_t6 (step 0.65 m, height -0.1 m, degree 5, started from rabbit_0.65_-0.05.yaml)
  rcbf_version: 0.1.0
  git: e2a947f-dirty
  date: 2026-12-22T08:28:02Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 154.404
  max_constraint_violation: 7.94985e-06
  feasible: true
  evaluations: 547
  seconds: 0.133554
  nlopt_status: 3
  settings.step_length: 0.65
  settings.step_height: -0.1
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
  constraint.periodicity: 8.28433e-07
  constraint.eigenvalue: -0.526098
  constraint.phase_velocity: -10.7866
  constraint.torque_q31: -0.986509
  constraint.torque_q32: -0.992231
  constraint.torque_q41: -0.998573
  constraint.torque_q42: -0.973732
  constraint.normal_force: -0.216804
  constraint.friction+: 7.94985e-06
  constraint.friction-: -0.353577
  constraint.torso: -0.870304
  constraint.clearance: 1.17253e-06
  constraint.corner_previous_front: -0.489883
  constraint.corner_current_front: -3.40698
  constraint.clearance_mid: -3.78055
  constraint.swing_descent: -2.61581
  constraint.impact_friction+: -0.825679
  constraint.impact_friction-: -0.107654
  constraint.liftoff: -0.268001
