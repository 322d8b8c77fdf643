format: rcbf-gait-1
model:
  file: models/rabbit.yaml
  load_mass: 0
  rotor_inertia: false
  femur_length: 0.40000000000000002
  tibia_length: 0.40000000000000002
phase:
  theta_plus: -0.24361728157661638
  theta_minus: 0.14776325072562121
bezier:
  degree: 5
  coefficients:
    q31: [-0.9050559697126046, -0.8186864412415229, -0.45196446179401145, 0.04929047030108559, -0.26623532562156321, -0.30413410462567064]
    q32: [-0.30413410462567064, -0.48604726438070395, -0.81839822699875842, -1.2349548852180665, -1.4633570571000156, -0.9050559697126046]
    q41: [0.6464368412360586, 0.47237443684380614, 3.3808746038486385e-12, 7.1757030554325547e-14, 0, 0.22735417566666577]
    q42: [0.22735417566666577, 0.54817969143170708, 1.7999999999717133, 1.7999999999688236, 1.7999999999981893, 0.6464368412360586]
properties:
  dtheta_plus: 0.61297904151220939
  step_length: 0.29999999999999993
  step_height: 0.050000000000000003
  step_duration: 0.93208600065340586
  speed: 0.32185871238243635
  max_abs_torque: 36.887291079076071
  min_normal_force_mg: 0.35071479009620521
  max_friction_ratio: 0.6000229481770365
  swing_clearance_mid: 0.21800384996342587
  cost_of_transport: 0.40804946161709799
  torque_cost: 1095.9044260771311
  zero_dynamics_eigenvalue: 0.51176222390990733
  impact_friction_ratio: 0.1030336811421947
  liftoff_velocity: 0.44561227107416468
provenance:
  command: rcbf gait library --clearance-floor 0.06 --descent-rate 0.1 --step-first 0.3 --step-spacing 0.05 --step-count 8 --max-seconds 60 --height-min -0.2 --height-max 0.2 --height-spacing 0.05 --out gaits/heights (step 0.3 m, height 0.05 m, degree 5, started from rabbit_0.30.yaml)
  rcbf_version: 0.1.0
  git: 90ac1b8-dirty
  date: 2026-12-22T07:15:43Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 1095.9
  max_constraint_violation: 7.83116e-06
  feasible: true
  evaluations: 2194
  seconds: 0.35189
  nlopt_status: 3
  settings.step_length: 0.3
  settings.step_height: 0.05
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
  constraint.periodicity: 5.63028e-07
  constraint.eigenvalue: -0.388238
  constraint.phase_velocity: -1.45163
  constraint.torque_q31: -0.952826
  constraint.torque_q32: -0.939526
  constraint.torque_q41: -0.957124
  constraint.torque_q42: -0.947004
  constraint.normal_force: -0.150715
  constraint.friction+: 7.83116e-06
  constraint.friction-: -0.420866
  constraint.clearance: 7.88159e-07
  constraint.corner_current_back: -4.10826
  constraint.corner_target_near: -0.437821
  constraint.clearance_mid: -3.36008
  constraint.swing_descent: -19.2704
  constraint.impact_friction+: -0.699331
  constraint.impact_friction-: -0.494349
  constraint.liftoff: -0.507307
