format: rcbf-gait-1
model:
  file: models/rabbit.yaml
  load_mass: 10
  load_position: 0.23999999999999999
  rotor_inertia: false
  femur_length: 0.40000000000000002
  tibia_length: 0.40000000000000002
phase:
  theta_plus: -0.028374786220425899
  theta_minus: 0.43345165250991985
bezier:
  degree: 5
  coefficients:
    q31: [0.33733272411866455, 1.6817773576275061, -0.77928860759735896, 0.18463493589789517, 0.21337563092548126, 0.23345165250992]
    q32: [0.23345165250992, 0.6576846000408989, 1.4999999999889302, -0.92557088703545554, -0.30618338022580888, 0.33733272411866455]
    q41: [0.068584979321819145, -1.5840953991617197, 1.7999999998755438, 0.40727232375064165, 0.8610272281364747, 1.2]
    q42: [1.2, 1.3438731255171152, 1.8, 1.8, 1.0193800972997351, 0.068584979321819145]
properties:
  dtheta_plus: 0
  step_length: 0.29999999999999999
  step_height: -0.20000000000000001
  step_duration: 455668.78270000871
  speed: 6.583729484876872e-07
  max_abs_torque: 3034.1812156714618
  min_normal_force_mg: -22.882771955804024
  max_friction_ratio: 0.50652980090987332
  swing_clearance_mid: 0.3394142701533166
  cost_of_transport: 613.62612711043232
  torque_cost: 8709835543.1714516
  zero_dynamics_eigenvalue: -69.283754279824535
  impact_friction_ratio: 0.018553632990993271
  liftoff_velocity: 0
provenance:
  command: rcbf gait library --clearance-floor 0.06 --descent-rate 0.1 --friction 0.5 --torso-max 0.6 --step-first 0.3 --step-spacing 0.05 --step-count 8 --max-seconds 60 --height-min -0.2 --height-max 0.2 --height-spacing 0.05 --out /tmp/heights_t6 (step 0.3 m, height -0.2 m, degree 5, started from rabbit_0.30_-0.15.yaml)
  rcbf_version: 0.1.0
  git: e2a947f-dirty
  date: 2026-12-22T08:27:39Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 6.71127e+10
  max_constraint_violation: 1727.29
  feasible: false
  evaluations: 781
  seconds: 0.26768
  nlopt_status: 3
  settings.step_length: 0.3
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
  constraint.periodicity: -120.1
  constraint.eigenvalue: -70.1838
  constraint.phase_velocity: 1727.29
  constraint.torque_q31: -0.88545
  constraint.torque_q32: -0.931428
  constraint.torque_q41: -0.894417
  constraint.torque_q42: -0.989201
  constraint.normal_force: 0.0614985
  constraint.friction+: 0.00167031
  constraint.friction-: 0.00076462
  constraint.torso: -0.155227
  constraint.clearance: 5.14841e-06
  constraint.corner_previous_front: -2.90578
  constraint.corner_current_front: -1.24324
  constraint.clearance_mid: -5.78829
  constraint.swing_descent: -10.8807
  constraint.impact_friction+: -0.481364
  constraint.impact_friction-: -0.518464
  constraint.liftoff: -0.383013
