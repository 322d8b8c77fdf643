format: rcbf-gait-1
model:
  file: models/rabbit.yaml
  load_mass: 0
  rotor_inertia: false
  femur_length: 0.40000000000000002
  tibia_length: 0.40000000000000002
phase:
  theta_plus: -0.3537563204250781
  theta_minus: 0.25627580589659343
bezier:
  degree: 5
  coefficients:
    q31: [-0.97110943337781397, -2.0048119566713671, -0.19142301521847407, 0.24902698396092207, 0.82715298286762973, 0.020509956469926927]
    q32: [0.020509956469926927, -1.2118830910163514, -0.11197607587350952, -1.5, -1.4999815009181416, -0.97110943337781397]
    q41: [0.92704238228890556, 0.85235886535331651, 1.4459117107426924e-21, 0.30817554393991115, 1.3185258964095261e-21, 0.16386785523676686]
    q42: [0.16386785523676686, 0.40530991064531213, 1.8, 1.3357383359388555, 1.8, 0.92704238228890556]
properties:
  dtheta_plus: 0.37707704751249993
  step_length: 0.44999999999999996
  step_height: 0.10000000000000001
  step_duration: 1.3480364211464455
  speed: 0.3338188738382119
  max_abs_torque: 69.797930768099079
  min_normal_force_mg: 0.81675391927951979
  max_friction_ratio: 0.19096449270271437
  swing_clearance_mid: 0.19106115948069058
  cost_of_transport: 0.65238941145069884
  torque_cost: 4394.9622868550787
  zero_dynamics_eigenvalue: 0.54109406013819494
  impact_friction_ratio: 0.35733295787142538
  liftoff_velocity: 0.20666186014049881
provenance:
  command: rcbf gait library --clearance-floor 0.06 --descent-rate 0.1 --speed-min 0.3 --friction 0.5 --torso-max 0.6 --step-first 0.3 --step-spacing 0.05 --step-count 8 --max-seconds 60 --height-min -0.2 --height-max 0.2 --height-spacing 0.05 --out gaits/heights_grid/m0 (step 0.45 m, height 0.1 m, degree 5, started from rabbit_0.45_+0.05.yaml)
  rcbf_version: 0.1.0
  git: 5f7d850-dirty
  date: 2026-12-22T10:31:51Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 4394.96
  max_constraint_violation: 2.29787e-06
  feasible: true
  evaluations: 4432
  seconds: 1.20519
  nlopt_status: 3
  settings.step_length: 0.45
  settings.step_height: 0.1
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
  constraint.periodicity: -2.29787e-06
  constraint.eigenvalue: -0.358906
  constraint.phase_velocity: -2.5547
  constraint.torque_q31: -0.783477
  constraint.torque_q32: -0.950003
  constraint.torque_q41: -0.922607
  constraint.torque_q42: -0.988225
  constraint.normal_force: -0.616754
  constraint.friction+: -0.406263
  constraint.friction-: -0.307103
  constraint.torso: -5.57332e-14
  constraint.clearance: -2.89491e-13
  constraint.corner_current_back: -2.4333
  constraint.corner_target_near: -4.47908
  constraint.clearance_mid: -2.82122
  constraint.swing_descent: -32.5312
  constraint.impact_friction+: -0.134347
  constraint.impact_friction-: -0.807338
  constraint.liftoff: -0.417166
  constraint.speed_min: -0.112958
