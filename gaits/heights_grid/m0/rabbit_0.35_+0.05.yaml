format: rcbf-gait-1
model:
  file: models/rabbit.yaml
  load_mass: 0
  rotor_inertia: false
  femur_length: 0.40000000000000002
  tibia_length: 0.40000000000000002
phase:
  theta_plus: -0.27038662019306259
  theta_minus: 0.18539609097333315
bezier:
  degree: 5
  coefficients:
    q31: [-0.94718657878563683, -0.87784980886929731, -0.49678265458787235, 0.12884776429356767, -0.25687959108466935, -0.26834234734880968]
    q32: [-0.26834234734880968, -0.43428881361377603, -0.75220930027335109, -1.1114944847485384, -1.4999970040058883, -0.94718657878563683]
    q41: [0.63037862790070842, 0.4789296632794241, 8.1725432979112324e-17, 3.6481899343617847e-16, 5.6925231811295007e-19, 0.1842555873598456]
    q42: [0.1842555873598456, 0.45719059536102397, 1.7999999999999998, 1.799999999999996, 1.8, 0.63037862790070842]
properties:
  dtheta_plus: 0.69761467836499502
  step_length: 0.34999999999999992
  step_height: 0.050000000000000003
  step_duration: 0.9871904434854275
  speed: 0.35454151963249475
  max_abs_torque: 41.348900140605913
  min_normal_force_mg: 0.44178536552631081
  max_friction_ratio: 0.50001832281169734
  swing_clearance_mid: 0.21507450201802436
  cost_of_transport: 0.3424313487197681
  torque_cost: 999.46450483110436
  zero_dynamics_eigenvalue: 0.5097753220047766
  impact_friction_ratio: 0.14949249439479784
  liftoff_velocity: 0.43225873235487516
provenance:
  command: rcbf gait library --clearance-floor 0.06 --descent-rate 0.1 --speed-min 0.3 --friction 0.5 --torso-max 0.6 --step-first 0.3 --step-spacing 0.05 --step-count 8 --max-seconds 60 --height-min -0.2 --height-max 0.2 --height-spacing 0.05 --out gaits/heights_grid/m0 (step 0.35 m, height 0.05 m, degree 5, started from rabbit_0.35.yaml)
  rcbf_version: 0.1.0
  git: 5f7d850-dirty
  date: 2026-12-22T10:31:44Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 999.465
  max_constraint_violation: 7.90517e-06
  feasible: true
  evaluations: 988
  seconds: 0.305691
  nlopt_status: 3
  settings.step_length: 0.35
  settings.step_height: 0.05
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
  constraint.periodicity: 7.25736e-07
  constraint.eigenvalue: -0.390225
  constraint.phase_velocity: -1.70143
  constraint.torque_q31: -0.947582
  constraint.torque_q32: -0.924012
  constraint.torque_q41: -0.957385
  constraint.torque_q42: -0.96081
  constraint.normal_force: -0.241786
  constraint.friction+: 7.90517e-06
  constraint.friction-: -0.358024
  constraint.torso: -0.342001
  constraint.clearance: 7.8725e-07
  constraint.corner_current_back: -4.17647
  constraint.corner_target_near: -0.270023
  constraint.clearance_mid: -3.30149
  constraint.swing_descent: -16.0522
  constraint.impact_friction+: -0.642354
  constraint.impact_friction-: -0.346655
  constraint.liftoff: -0.43773
  constraint.speed_min: -0.181801
