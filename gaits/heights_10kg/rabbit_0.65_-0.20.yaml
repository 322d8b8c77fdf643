format: rcbf-gait-1
model:
  file: models/rabbit.yaml
  load_mass: 10
  load_position: 0.23999999999999999
  rotor_inertia: false
  femur_length: 0.40000000000000002
  tibia_length: 0.40000000000000002
phase:
  theta_plus: -0.15377067980454256
  theta_minus: 0.7305932555985345
bezier:
  degree: 5
  coefficients:
    q31: [-0.11043677227942596, 0.11988308445154054, 0.19165985509787076, 0.39615743203982196, 0.54543995363035336, 0.68551343955956601]
    q32: [0.68551343955956601, 0.58814944587941709, -0.064350321068424213, -0.54448354886872763, -0.47258154095340388, -0.11043677227942596]
    q41: [0.12669382396789727, -0.022730178497966824, 0, 3.2318727390945041e-16, 0.16063252603213518, 0.30352127109606752]
    q42: [0.30352127109606752, 0.68240626216473421, 1.8, 1.8, 1.3559824928662607, 0.12669382396789727]
properties:
  dtheta_plus: 1.3610816524219125
  step_length: 0.65000000000000002
  step_height: -0.20000000000000001
  step_duration: 0.57846564449104121
  speed: 1.1236622367986915
  max_abs_torque: 41.63798474310331
  min_normal_force_mg: 0.19729768587280097
  max_friction_ratio: 0.41324018612525526
  swing_clearance_mid: 0.25468425638891606
  cost_of_transport: 0.19971838125578648
  torque_cost: 137.67001960628346
  zero_dynamics_eigenvalue: 0.3059168178859743
  impact_friction_ratio: 0.26787417013189385
  liftoff_velocity: 0.78680344959739545
provenance:
  command: rcbf gait library --clearance-floor 0.06 --descent-rate 0.1 --friction 0.5 --torso-max 0.6 --step-first 0.3 --step-spacing 0.05 --step-count 8 --max-seconds 60 --height-min -0.2 --height-max 0.2 --height-spacing 0.05 --out /tmp/heights_t6 (step 0.65 m, height -0.2 m, degree 5, started from rabbit_0.65_-0.15.yaml)
  rcbf_version: 0.1.0
  git: e2a947f-dirty
  date: 2026-12-22T08:28:02Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 137.67
  max_constraint_violation: 5.43698e-06
  feasible: true
  evaluations: 571
  seconds: 0.155381
  nlopt_status: 3
  settings.step_length: 0.65
  settings.step_height: -0.2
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
  constraint.clearance: -2.15044e-07
  constraint.corner_previous_front: -0.0685498
  constraint.corner_current_front: -3.82355
  constraint.clearance_mid: -4.09369
  constraint.swing_descent: -4.39485
  constraint.impact_friction+: -0.741723
  constraint.impact_friction-: -0.224221
  constraint.liftoff: -0.268076
