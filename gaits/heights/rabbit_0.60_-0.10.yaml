format: rcbf-gait-1
model:
  file: models/rabbit.yaml
  load_mass: 0
  rotor_inertia: false
  femur_length: 0.40000000000000002
  tibia_length: 0.40000000000000002
phase:
  theta_plus: -0.22337999689689175
  theta_minus: 0.55891656863019956
bezier:
  degree: 5
  coefficients:
    q31: [-0.2736867880478776, -0.061722882618835573, 0.12557366574584222, 0.24447711456528665, 0.40210439852826058, 0.53782382131945217]
    q32: [0.53782382131945217, 0.47665985046563353, -0.003032162687152846, -0.67044526825680029, -0.61471759829668371, -0.2736867880478776]
    q41: [0.17685312124541597, 0.033786202954696032, 0, 8.6592873029521668e-17, 3.7600683236701989e-16, 0.11842503356493905]
    q42: [0.11842503356493905, 0.43478989596516116, 1.8, 1.7999999999999998, 1.2262551599389799, 0.17685312124541597]
properties:
  dtheta_plus: 1.3008523824300298
  step_length: 0.59999999999999998
  step_height: -0.10000000000000001
  step_duration: 0.66553078625890272
  speed: 0.90153605571386719
  max_abs_torque: 21.454707216427732
  min_normal_force_mg: 0.34398635253691967
  max_friction_ratio: 0.60002532713559487
  swing_clearance_mid: 0.23810005252899755
  cost_of_transport: 0.13372456814302897
  torque_cost: 84.767226707992137
  zero_dynamics_eigenvalue: 0.40236665381770081
  impact_friction_ratio: 0.39276144146078001
  liftoff_velocity: 0.72142709756740708
provenance:
  command: rcbf gait library --clearance-floor 0.06 --descent-rate 0.1 --step-first 0.3 --step-spacing 0.05 --step-count 8 --max-seconds 60 --height-min -0.2 --height-max 0.2 --height-spacing 0.05 --out gaits/heights (step 0.6 m, height -0.1 m, degree 5, started from rabbit_0.60_-0.05.yaml)
  rcbf_version: 0.1.0
  git: 90ac1b8-dirty
  date: 2026-12-22T07:15:58Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 84.7673
  max_constraint_violation: 8.72418e-06
  feasible: true
  evaluations: 597
  seconds: 0.0937137
  nlopt_status: 3
  settings.step_length: 0.6
  settings.step_height: -0.1
  settings.stone_width: 0.05
  settings.corner_clearance: 0.02
  settings.speed: free
  settings.degree: 5
  settings.torque_limit: 150
  settings.min_normal_fraction: 0.2
  settings.friction: 0.6
  settings.clearance_mid: 0.05
  settings.clearance_floor: 0.06
  settings.max_eigenvalue: 0.9
  settings.samples: 26
  settings.steps: 100
  settings.final_steps: 400
  settings.final_samples: 201
  constraint.periodicity: 8.74748e-07
  constraint.eigenvalue: -0.497633
  constraint.phase_velocity: -17.5322
  constraint.torque_q31: -0.996673
  constraint.torque_q32: -0.996351
  constraint.torque_q41: -0.999172
  constraint.torque_q42: -0.979542
  constraint.normal_force: -0.143987
  constraint.friction+: 8.72418e-06
  constraint.friction-: -0.355067
  constraint.clearance: 9.48166e-07
  constraint.corner_previous_front: -0.40964
  constraint.corner_current_front: -3.32025
  constraint.clearance_mid: -3.762
  constraint.swing_descent: -3.19065
  constraint.impact_friction+: -0.924044
  constraint.impact_friction-: -0.192894
  constraint.liftoff: -0.312039
