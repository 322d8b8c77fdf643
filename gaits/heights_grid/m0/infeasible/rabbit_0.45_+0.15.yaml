format: rcbf-gait-1
model:
  file: models/rabbit.yaml
  load_mass: 0
  rotor_inertia: false
  femur_length: 0.40000000000000002
  tibia_length: 0.40000000000000002
phase:
  theta_plus: -0.36743848959969994
  theta_minus: 0.27092540054953662
bezier:
  degree: 5
  coefficients:
    q31: [-1.0979392857547874, -2.0213910350143633, -0.78208829895981657, 0.13249906693487334, 0.93107458359031037, 0.030845836138203298]
    q32: [0.030845836138203298, -0.966491611860679, 1.3916472776822228, -1.4999999999850842, -1.499999999997115, -1.0979392857547874]
    q41: [1.2000012, 1.3210191247284928, 2.766469317253166e-12, 1.0775250605285676, 2.0590909611976312e-12, 0.2191587365124916]
    q42: [0.2191587365124916, 0.44185131480411532, 1.7999999999965262, 1.7999999999389675, 1.7999999999737744, 1.2000012]
properties:
  dtheta_plus: 0.41559494249095352
  step_length: 0.44999999999999984
  step_height: 0.14999999999999999
  step_duration: 437280.05502215086
  speed: 1.0290887837937284e-06
  max_abs_torque: 146.23427459483577
  min_normal_force_mg: 0.75422596486000315
  max_friction_ratio: 0.84172837092887498
  swing_clearance_mid: 0.22452730978493721
  cost_of_transport: 1.6974243606644355
  torque_cost: 8518207152.6544695
  zero_dynamics_eigenvalue: 0.50268849014724415
  impact_friction_ratio: 0.49667149754127032
  liftoff_velocity: 0.11857088862225512
provenance:
  command: rcbf gait library --clearance-floor 0.06 --descent-rate 0.1 --speed-min 0.3 --friction 0.5 --torso-max 0.6 --step-first 0.3 --step-spacing 0.05 --step-count 8 --max-seconds 60 --height-min -0.2 --height-max 0.2 --height-spacing 0.05 --out gaits/heights_grid/m0 (step 0.45 m, height 0.15 m, degree 5, started from rabbit_0.45_+0.10.yaml)
  rcbf_version: 0.1.0
  git: 5f7d850-dirty
  date: 2026-12-22T10:31:52Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 14272.4
  max_constraint_violation: 0.151738
  feasible: false
  evaluations: 2195
  seconds: 0.579583
  nlopt_status: 3
  settings.step_length: 0.45
  settings.step_height: 0.15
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
  constraint.periodicity: -0.151738
  constraint.eigenvalue: -0.397312
  constraint.phase_velocity: -3.16501
  constraint.torque_q31: -0.00624674
  constraint.torque_q32: -0.604824
  constraint.torque_q41: -0.526241
  constraint.torque_q42: -0.969636
  constraint.normal_force: -0.539842
  constraint.friction+: 0.0705931
  constraint.friction-: 0.0369969
  constraint.torso: 0.00102527
  constraint.clearance: 0.00748954
  constraint.corner_current_back: -3.98355
  constraint.corner_target_near: -3.74099
  constraint.clearance_mid: -3.49055
  constraint.swing_descent: -30.7136
  constraint.impact_friction+: -0.00298106
  constraint.impact_friction-: -0.892635
  constraint.liftoff: -0.271202
  constraint.speed_min: -0.223561
