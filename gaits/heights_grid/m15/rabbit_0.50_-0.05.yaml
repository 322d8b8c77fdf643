format: rcbf-gait-1
model:
  file: models/rabbit.yaml
  load_mass: 15
  load_position: 0.23999999999999999
  rotor_inertia: false
  femur_length: 0.40000000000000002
  tibia_length: 0.40000000000000002
phase:
  theta_plus: -0.22057636207551146
  theta_minus: 0.42041627084532224
bezier:
  degree: 5
  coefficients:
    q31: [-0.25737947601365579, -0.0012457081692341387, 0.060491227605393938, 0.076799223343458775, 0.25586086258618346, 0.38572458644402607]
    q32: [0.38572458644402607, 0.3642900436437615, -0.16488816480573354, -0.87437751227884419, -0.67142914604371007, -0.25737947601365579]
    q41: [0.15981358537849388, -0.039852209852911963, 1.4129780109622611e-17, 2.7962463412995776e-17, 0, 0.15559072630479753]
    q42: [0.15559072630479753, 0.45629814425185683, 1.8, 1.7999999999999998, 1.1834512036715241, 0.15981358537849388]
properties:
  dtheta_plus: 1.1883971050283522
  step_length: 0.49999999999999989
  step_height: -0.050000000000000003
  step_duration: 0.69396242001022601
  speed: 0.72050011006738957
  max_abs_torque: 21.23367704826541
  min_normal_force_mg: 0.60175169253102112
  max_friction_ratio: 0.50001339075217666
  swing_clearance_mid: 0.21662766840621961
  cost_of_transport: 0.14729506100382109
  torque_cost: 82.342478714350705
  zero_dynamics_eigenvalue: 0.50890711515426845
  impact_friction_ratio: 0.33546706672451931
  liftoff_velocity: 0.64834610278092097
provenance:
  command: rcbf gait library --clearance-floor 0.06 --descent-rate 0.1 --speed-min 0.3 --friction 0.5 --torso-max 0.6 --reach-r1 0.5 --step-first 0.3 --step-spacing 0.05 --step-count 8 --max-seconds 60 --height-min -0.2 --height-max 0.2 --height-spacing 0.05 --out gaits/heights_grid --loads 0,5,10,15,20 (load 15 kg) (step 0.5 m, height -0.05 m, degree 5, started from rabbit_0.50.yaml)
  rcbf_version: 0.1.0
  git: 1323ce1-dirty
  date: 2026-12-22T11:14:43Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 82.3425
  max_constraint_violation: 8.02038e-06
  feasible: true
  evaluations: 733
  seconds: 0.118685
  nlopt_status: 3
  settings.step_length: 0.5
  settings.step_height: -0.05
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
  constraint.periodicity: 3.74681e-07
  constraint.eigenvalue: -0.391093
  constraint.phase_velocity: -9.73717
  constraint.torque_q31: -0.998006
  constraint.torque_q32: -0.996706
  constraint.torque_q41: -0.99912
  constraint.torque_q42: -0.979961
  constraint.normal_force: -0.401752
  constraint.friction+: 8.02038e-06
  constraint.friction-: -0.347606
  constraint.torso: -0.917236
  constraint.reach: -0.4
  constraint.clearance: 9.66756e-07
  constraint.corner_previous_front: -0.594052
  constraint.corner_current_front: -3.1907
  constraint.clearance_mid: -3.33255
  constraint.swing_descent: -2.6753
  constraint.impact_friction+: -0.792085
  constraint.impact_friction-: -0.15599
  constraint.liftoff: -0.338157
  constraint.speed_min: -1.40167
