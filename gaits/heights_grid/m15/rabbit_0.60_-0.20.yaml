format: rcbf-gait-1
model:
  file: models/rabbit.yaml
  load_mass: 15
  load_position: 0.23999999999999999
  rotor_inertia: false
  femur_length: 0.40000000000000002
  tibia_length: 0.40000000000000002
phase:
  theta_plus: -0.13802398867447269
  theta_minus: 0.69235521576130399
bezier:
  degree: 5
  coefficients:
    q31: [-0.08604358367645204, 0.14130574127146664, 0.072419805104575533, 0.41410537517377827, 0.42225388914810347, 0.51877350417828638]
    q32: [0.51877350417828638, 0.4283433327819014, -0.37235345526857322, -0.45935177710501862, -0.43923538632476006, -0.08604358367645204]
    q41: [0.1182893025272008, -0.058540239738391092, 1.3213776181149149e-16, 0.044729865533139707, 0.37709363197847956, 0.56941353568927733]
    q42: [0.56941353568927733, 0.9088987754255351, 1.8, 1.8, 1.3194922765611579, 0.1182893025272008]
properties:
  dtheta_plus: 1.2129126389018439
  step_length: 0.60000000000000009
  step_height: -0.20000000000000001
  step_duration: 0.58687523155733257
  speed: 1.0223638138686475
  max_abs_torque: 42.062804795370432
  min_normal_force_mg: 0.19658495146753671
  max_friction_ratio: 0.36684481902469585
  swing_clearance_mid: 0.24832823799696693
  cost_of_transport: 0.23591710707674732
  torque_cost: 184.59495527779546
  zero_dynamics_eigenvalue: 0.29096325834732595
  impact_friction_ratio: 0.23012187435684014
  liftoff_velocity: 0.75899197163009025
provenance:
  command: rcbf gait library --clearance-floor 0.06 --descent-rate 0.1 --speed-min 0.3 --friction 0.5 --torso-max 0.6 --reach-r1 0.5 --step-first 0.3 --step-spacing 0.05 --step-count 8 --max-seconds 60 --height-min -0.2 --height-max 0.2 --height-spacing 0.05 --out gaits/heights_grid --loads 0,5,10,15,20 (load 15 kg) (step 0.6 m, height -0.2 m, degree 5, started from rabbit_0.60_-0.15.yaml)
  rcbf_version: 0.1.0
  git: 1323ce1-dirty
  date: 2026-12-22T11:14:48Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 184.595
  max_constraint_violation: 9.53234e-06
  feasible: true
  evaluations: 613
  seconds: 0.0994405
  nlopt_status: 3
  settings.step_length: 0.6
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
  constraint.periodicity: -9.53234e-06
  constraint.eigenvalue: -0.609037
  constraint.phase_velocity: -22.7461
  constraint.torque_q31: -0.99534
  constraint.torque_q32: -0.990106
  constraint.torque_q41: -0.986399
  constraint.torque_q42: -0.921365
  constraint.normal_force: 7.42177e-06
  constraint.friction+: -0.0558058
  constraint.friction-: -0.124415
  constraint.torso: -0.814792
  constraint.reach: -0.4
  constraint.clearance: -3.58941e-07
  constraint.corner_previous_front: -0.0197067
  constraint.corner_current_front: -3.89482
  constraint.clearance_mid: -3.96656
  constraint.swing_descent: -4.7837
  constraint.impact_friction+: -0.711525
  constraint.impact_friction-: -0.263004
  constraint.liftoff: -0.264594
  constraint.speed_min: -2.4079
