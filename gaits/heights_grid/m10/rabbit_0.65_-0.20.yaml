format: rcbf-gait-1
model:
  file: models/rabbit.yaml
  load_mass: 10
  load_position: 0.23999999999999999
  rotor_inertia: false
  femur_length: 0.40000000000000002
  tibia_length: 0.40000000000000002
phase:
  theta_plus: -0.15377067983814355
  theta_minus: 0.73059325557329913
bezier:
  degree: 5
  coefficients:
    q31: [-0.11043677164853176, 0.1198830850163027, 0.19165985763954108, 0.39615743280327659, 0.54543995488193298, 0.68551343997185643]
    q32: [0.68551343997185643, 0.58814944485891507, -0.064350316387598389, -0.54448354755611106, -0.47258153976621081, -0.11043677164853176]
    q41: [0.12669382381708555, -0.022730179636174741, 0, 4.5502519929250368e-16, 0.16063252551235488, 0.30352127139919455]
    q42: [0.30352127139919455, 0.68240626414484196, 1.8, 1.8, 1.3559824934660347, 0.12669382381708555]
properties:
  dtheta_plus: 1.3610816509767034
  step_length: 0.65000000000000013
  step_height: -0.20000000000000001
  step_duration: 0.57846564477404827
  speed: 1.1236622362489539
  max_abs_torque: 41.637984761047186
  min_normal_force_mg: 0.19729768584169022
  max_friction_ratio: 0.41324018641831495
  swing_clearance_mid: 0.25468425676160261
  cost_of_transport: 0.19971838130701206
  torque_cost: 137.67001960789602
  zero_dynamics_eigenvalue: 0.30591681791576458
  impact_friction_ratio: 0.26787417035002858
  liftoff_velocity: 0.78680344950623105
provenance:
  command: rcbf gait library --clearance-floor 0.06 --descent-rate 0.1 --speed-min 0.3 --friction 0.5 --torso-max 0.6 --step-first 0.3 --step-spacing 0.05 --step-count 8 --max-seconds 60 --height-min -0.2 --height-max 0.2 --height-spacing 0.05 --out gaits/heights_grid/m10 (step 0.65 m, height -0.2 m, degree 5, started from rabbit_0.65_-0.15.yaml)
  rcbf_version: 0.1.0
  git: 5f7d850-dirty
  date: 2026-12-22T10:33:12Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 137.67
  max_constraint_violation: 5.43698e-06
  feasible: true
  evaluations: 571
  seconds: 0.139466
  nlopt_status: 3
  settings.step_length: 0.65
  settings.step_height: -0.2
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
  constraint.periodicity: -4.97157e-06
  constraint.eigenvalue: -0.594083
  constraint.phase_velocity: -30.0154
  constraint.torque_q31: -0.996102
  constraint.torque_q32: -0.996704
  constraint.torque_q41: -0.997391
  constraint.torque_q42: -0.922945
  constraint.normal_force: 5.43698e-06
  constraint.friction+: -0.0278251
  constraint.friction-: -0.147815
  constraint.torso: -0.822199
  constraint.clearance: -2.15047e-07
  constraint.corner_previous_front: -0.0685498
  constraint.corner_current_front: -3.82355
  constraint.clearance_mid: -4.09369
  constraint.swing_descent: -4.39485
  constraint.impact_friction+: -0.741723
  constraint.impact_friction-: -0.224221
  constraint.liftoff: -0.268076
  constraint.speed_min: -2.74555
