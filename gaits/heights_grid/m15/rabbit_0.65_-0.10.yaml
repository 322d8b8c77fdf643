format: rcbf-gait-1
model:
  file: models/rabbit.yaml
  load_mass: 15
  load_position: 0.23999999999999999
  rotor_inertia: false
  femur_length: 0.40000000000000002
  tibia_length: 0.40000000000000002
phase:
  theta_plus: -0.26875625482864857
  theta_minus: 0.57961489760215623
bezier:
  degree: 5
  coefficients:
    q31: [-0.34894847180007554, -0.17692676969881455, 0.046004560533177981, 0.11118396698221258, 0.31203450404828259, 0.55845718517270071]
    q32: [0.55845718517270071, 0.47653873823520049, -0.020991058089041687, -0.86681703908917918, -0.81395876752951923, -0.34894847180007554]
    q41: [0.14402440505361516, 0.0025523526961229726, 0, 0, 4.278697359320926e-15, 0.025955395969672234]
    q42: [0.025955395969672234, 0.29924544037364875, 1.7999999999999847, 1.8, 1.3393915095697582, 0.14402440505361516]
properties:
  dtheta_plus: 1.1103494005272454
  step_length: 0.65000000000000002
  step_height: -0.10000000000000001
  step_duration: 0.86278123557926512
  speed: 0.75337753441472877
  max_abs_torque: 25.795749519192945
  min_normal_force_mg: 0.4396462424230751
  max_friction_ratio: 0.50001805053263937
  swing_clearance_mid: 0.23500084355684661
  cost_of_transport: 0.17593053266702002
  torque_cost: 169.13528832884265
  zero_dynamics_eigenvalue: 0.36714006774320801
  impact_friction_ratio: 0.36828536173988408
  liftoff_velocity: 0.62169312498105167
provenance:
  command: rcbf gait library --clearance-floor 0.06 --descent-rate 0.1 --speed-min 0.3 --friction 0.5 --torso-max 0.6 --reach-r1 0.5 --step-first 0.35 --step-spacing 0.05 --step-count 7 --max-seconds 60 --height-min -0.2 --height-max 0.2 --height-spacing 0.05 --out gaits/heights_grid/m15 --fallback gaits/heights_grid/m10 (step 0.65 m, height -0.1 m, degree 5, started from rabbit_0.65_-0.05.yaml)
  rcbf_version: 0.1.0
  git: 62c4aaf-dirty
  date: 2026-12-22T10:58:36Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 169.135
  max_constraint_violation: 7.97838e-06
  feasible: true
  evaluations: 648
  seconds: 0.122081
  nlopt_status: 3
  settings.step_length: 0.65
  settings.step_height: -0.1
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
  constraint.periodicity: 7.83666e-07
  constraint.eigenvalue: -0.53286
  constraint.phase_velocity: -9.32404
  constraint.torque_q31: -0.983947
  constraint.torque_q32: -0.992273
  constraint.torque_q41: -0.998619
  constraint.torque_q42: -0.970426
  constraint.normal_force: -0.239646
  constraint.friction+: 7.97838e-06
  constraint.friction-: -0.389615
  constraint.torso: -0.861395
  constraint.reach: -0.4
  constraint.clearance: 1.17616e-06
  constraint.corner_previous_front: -0.45353
  constraint.corner_current_front: -3.44201
  constraint.clearance_mid: -3.70002
  constraint.swing_descent: -2.56553
  constraint.impact_friction+: -0.814785
  constraint.impact_friction-: -0.123599
  constraint.liftoff: -0.260158
  constraint.speed_min: -1.51126
