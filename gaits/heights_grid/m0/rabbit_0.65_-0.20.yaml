format: rcbf-gait-1
model:
  file: models/rabbit.yaml
  load_mass: 0
  rotor_inertia: false
  femur_length: 0.40000000000000002
  tibia_length: 0.40000000000000002
phase:
  theta_plus: -0.15066699069723899
  theta_minus: 0.7332525030022804
bezier:
  degree: 5
  coefficients:
    q31: [-0.09781723288199623, 0.12555467068383078, 0.31360634558872863, 0.46095933948795775, 0.59017688943691238, 0.7228678489764625]
    q32: [0.7228678489764625, 0.64891421226941803, 0.12479731593595862, -0.47153928826098324, -0.40808288233738488, -0.09781723288199623]
    q41: [0.15156017488899592, 0.027396235749872128, 2.4560472047379127e-16, 5.0486551788145317e-17, 0.15196443631671688, 0.27802899857111724]
    q42: [0.27802899857111724, 0.62241689051885007, 1.8, 1.7999999999999994, 1.2795456825800073, 0.15156017488899592]
properties:
  dtheta_plus: 1.3949748367946926
  step_length: 0.64999999999999991
  step_height: -0.20000000000000001
  step_duration: 0.57856065792870348
  speed: 1.1234777047009303
  max_abs_torque: 35.293363858928778
  min_normal_force_mg: 0.19802598721067366
  max_friction_ratio: 0.50002607796753906
  swing_clearance_mid: 0.25678346192330109
  cost_of_transport: 0.16805339092722615
  torque_cost: 111.62547899792783
  zero_dynamics_eigenvalue: 0.30046704810215391
  impact_friction_ratio: 0.30434696998049848
  liftoff_velocity: 0.78416530674002416
provenance:
  command: rcbf gait library --clearance-floor 0.06 --descent-rate 0.1 --speed-min 0.3 --friction 0.5 --torso-max 0.6 --step-first 0.3 --step-spacing 0.05 --step-count 8 --max-seconds 60 --height-min -0.2 --height-max 0.2 --height-spacing 0.05 --out gaits/heights_grid/m0 (step 0.65 m, height -0.2 m, degree 5, started from rabbit_0.65_-0.15.yaml)
  rcbf_version: 0.1.0
  git: 5f7d850-dirty
  date: 2026-12-22T10:32:09Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 111.625
  max_constraint_violation: 5.51358e-06
  feasible: true
  evaluations: 507
  seconds: 0.12271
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
  constraint.periodicity: -1.81355e-06
  constraint.eigenvalue: -0.599533
  constraint.phase_velocity: -31.2745
  constraint.torque_q31: -0.996954
  constraint.torque_q32: -0.996481
  constraint.torque_q41: -0.998165
  constraint.torque_q42: -0.944639
  constraint.normal_force: 1.7827e-06
  constraint.friction+: 5.51358e-06
  constraint.friction-: -0.152464
  constraint.torso: -0.785617
  constraint.clearance: 1.71752e-07
  constraint.corner_previous_front: -0.0955379
  constraint.corner_current_front: -3.68769
  constraint.clearance_mid: -4.13567
  constraint.swing_descent: -4.65995
  constraint.impact_friction+: -0.769498
  constraint.impact_friction-: -0.187176
  constraint.liftoff: -0.268837
  constraint.speed_min: -2.74493
