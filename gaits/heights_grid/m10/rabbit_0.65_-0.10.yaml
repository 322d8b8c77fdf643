format: rcbf-gait-1
model:
  file: models/rabbit.yaml
  load_mass: 10
  load_position: 0.23999999999999999
  rotor_inertia: false
  femur_length: 0.40000000000000002
  tibia_length: 0.40000000000000002
phase:
  theta_plus: -0.26836376320656968
  theta_minus: 0.58018491291861629
bezier:
  degree: 5
  coefficients:
    q31: [-0.36909368068026516, -0.20499298128281704, 0.038168203094389667, 0.13923404150601415, 0.31342070764371283, 0.54563437998399922]
    q32: [0.54563437998399922, 0.46879588502136577, -0.0040421429235548379, -0.80692737617394927, -0.80235716967088899, -0.36909368068026516]
    q41: [0.1551274054651702, 0.022840842922644905, 0, 3.4421232572619666e-16, 0, 0.022768636387013409]
    q42: [0.022768636387013409, 0.27769047690638404, 1.8, 1.7999999999999998, 1.3302952224651081, 0.1551274054651702]
properties:
  dtheta_plus: 1.1407009797374326
  step_length: 0.65000000000000002
  step_height: -0.10000000000000001
  step_duration: 0.83133900439536002
  speed: 0.78187116996002204
  max_abs_torque: 24.311238780355826
  min_normal_force_mg: 0.41680522661630492
  max_friction_ratio: 0.50001895663739582
  swing_clearance_mid: 0.23902758867254156
  cost_of_transport: 0.16563194694405128
  torque_cost: 154.40347320663651
  zero_dynamics_eigenvalue: 0.37390150564294855
  impact_friction_ratio: 0.38465625011821369
  liftoff_velocity: 0.6350355201203558
provenance:
  command: rcbf gait library --clearance-floor 0.06 --descent-rate 0.1 --speed-min 0.3 --friction 0.5 --torso-max 0.6 --step-first 0.3 --step-spacing 0.05 --step-count 8 --max-seconds 60 --height-min -0.2 --height-max 0.2 --height-spacing 0.05 --out gaits/heights_grid/m10 (step 0.65 m, height -0.1 m, degree 5, started from rabbit_0.65_-0.05.yaml)
  rcbf_version: 0.1.0
  git: 5f7d850-dirty
  date: 2026-12-22T10:33:12Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 154.404
  max_constraint_violation: 7.9498e-06
  feasible: true
  evaluations: 547
  seconds: 0.131357
  nlopt_status: 3
  settings.step_length: 0.65
  settings.step_height: -0.1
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
  constraint.periodicity: 8.27774e-07
  constraint.eigenvalue: -0.526098
  constraint.phase_velocity: -10.7865
  constraint.torque_q31: -0.986509
  constraint.torque_q32: -0.992231
  constraint.torque_q41: -0.998573
  constraint.torque_q42: -0.973732
  constraint.normal_force: -0.216805
  constraint.friction+: 7.9498e-06
  constraint.friction-: -0.353577
  constraint.torso: -0.870304
  constraint.clearance: 1.17252e-06
  constraint.corner_previous_front: -0.489882
  constraint.corner_current_front: -3.40698
  constraint.clearance_mid: -3.78055
  constraint.swing_descent: -2.61582
  constraint.impact_friction+: -0.825679
  constraint.impact_friction-: -0.107654
  constraint.liftoff: -0.268001
  constraint.speed_min: -1.60623
