format: rcbf-gait-1
model:
  file: models/rabbit.yaml
  load_mass: 10
  load_position: 0.23999999999999999
  rotor_inertia: false
  femur_length: 0.40000000000000002
  tibia_length: 0.40000000000000002
phase:
  theta_plus: -0.22622268659384454
  theta_minus: 0.55610022407891802
bezier:
  degree: 5
  coefficients:
    q31: [-0.26591005229028492, -0.038294390256555622, 0.09267485315362399, 0.15684468840488183, 0.36603495041715289, 0.51412755614929029]
    q32: [0.51412755614929029, 0.41580399026392989, -0.10013286916928661, -0.79723022409349698, -0.67460044379889683, -0.26591005229028492]
    q41: [0.14894900041748257, -0.019334805987777343, 3.1138095811370555e-17, 0, 2.4849549089435687e-16, 0.15351960488385732]
    q42: [0.15351960488385732, 0.55049200632614992, 1.7999999999999996, 1.8, 1.2633209777226659, 0.14894900041748257]
properties:
  dtheta_plus: 1.2374396087554134
  step_length: 0.60000000000000009
  step_height: -0.10000000000000001
  step_duration: 0.68815035836085581
  speed: 0.87190247408890986
  max_abs_torque: 23.352518152775694
  min_normal_force_mg: 0.32228973126301119
  max_friction_ratio: 0.50002699931179317
  swing_clearance_mid: 0.23481832317071097
  cost_of_transport: 0.15695745084128329
  torque_cost: 101.78826225242909
  zero_dynamics_eigenvalue: 0.39178510565655222
  impact_friction_ratio: 0.34286970206816381
  liftoff_velocity: 0.71862858122191031
provenance:
  command: rcbf gait library --clearance-floor 0.06 --descent-rate 0.1 --friction 0.5 --step-first 0.3 --step-spacing 0.05 --step-count 8 --max-seconds 60 --height-min -0.2 --height-max 0.2 --height-spacing 0.05 --out /tmp/heights_m10f (step 0.6 m, height -0.1 m, degree 5, started from rabbit_0.60_-0.05.yaml)
  rcbf_version: 0.1.0
  git: 1920049-dirty
  date: 2026-12-22T08:05:42Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 101.788
  max_constraint_violation: 8.73346e-06
  feasible: true
  evaluations: 664
  seconds: 0.187024
  nlopt_status: 3
  settings.step_length: 0.6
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
  constraint.periodicity: 6.73149e-07
  constraint.eigenvalue: -0.508215
  constraint.phase_velocity: -15.5743
  constraint.torque_q31: -0.994999
  constraint.torque_q32: -0.994436
  constraint.torque_q41: -0.999162
  constraint.torque_q42: -0.975763
  constraint.normal_force: -0.12229
  constraint.friction+: 8.73346e-06
  constraint.friction-: -0.322299
  constraint.clearance: 9.69445e-07
  constraint.corner_previous_front: -0.332382
  constraint.corner_current_front: -3.45649
  constraint.clearance_mid: -3.69637
  constraint.swing_descent: -3.05153
  constraint.impact_friction+: -0.797306
  constraint.impact_friction-: -0.148636
  constraint.liftoff: -0.305745
