format: rcbf-gait-1
model:
  file: models/rabbit.yaml
  load_mass: 15
  load_position: 0.23999999999999999
  rotor_inertia: false
  femur_length: 0.40000000000000002
  tibia_length: 0.40000000000000002
phase:
  theta_plus: -0.44184484277304187
  theta_minus: 0.3402516542872755
bezier:
  degree: 5
  coefficients:
    q31: [-1.190824852097047, -1.6264828790578634, -0.49280414990600963, 0.18846020894640073, -0.29517937593857596, -0.19238062424938351]
    q32: [-0.19238062424938351, -0.37497568137181458, 0.1469856056262285, -1.1579170987785463, -1.4821277867894209, -1.190824852097047]
    q41: [0.46079532347116786, 1.0571596789063946, 0, 0, 0.021216402548333405, 0.028099861896475523]
    q42: [0.028099861896475523, 0.13004752826987695, 1.6106307792048269, 1.1047552072324214, 0.77398758506698562, 0.46079532347116786]
properties:
  dtheta_plus: 0.86072380330463516
  step_length: 0.59999999999999998
  step_height: 0.050000000000000003
  step_duration: 1.2739785479475645
  speed: 0.47096554409540597
  max_abs_torque: 86.947387876370811
  min_normal_force_mg: 1.0122553547026454
  max_friction_ratio: 0.49999557781399517
  swing_clearance_mid: 0.10229286562730094
  cost_of_transport: 0.36675001802849544
  torque_cost: 3343.9908200128721
  zero_dynamics_eigenvalue: 0.47715094241111455
  impact_friction_ratio: 0.21192379229341635
  liftoff_velocity: 0.25703372178774453
provenance:
  command: rcbf gait library --clearance-floor 0.06 --descent-rate 0.1 --speed-min 0.3 --friction 0.5 --torso-max 0.6 --reach-r1 0.5 --touchdown-forward 0 --contact-pull-mass 200 --step-first 0.3 --step-spacing 0.05 --step-count 8 --max-seconds 60 --height-min -0.2 --height-max 0.2 --height-spacing 0.05 --out gaits/heights_grid_pull --loads 0,5,10,15,20 (load 15 kg) (step 0.6 m, height 0.05 m, degree 5, started from rabbit_0.60.yaml)
  rcbf_version: 0.1.0
  git: 36f80cc-dirty
  date: 2026-12-22T13:43:00Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 3343.96
  max_constraint_violation: 8.55084e-06
  feasible: true
  evaluations: 4284
  seconds: 1.04526
  nlopt_status: 3
  settings.step_length: 0.6
  settings.step_height: 0.05
  settings.stone_width: 0.05
  settings.corner_clearance: 0.02
  settings.speed: free
  settings.reach_R1: 0.5
  settings.speed_min: 0.3
  settings.contact_pull_mass: 200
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
  constraint.periodicity: -8.55084e-06
  constraint.eigenvalue: -0.422849
  constraint.phase_velocity: -1.74302
  constraint.torque_q31: -0.663993
  constraint.torque_q32: -0.95158
  constraint.torque_q41: -0.9567
  constraint.torque_q42: -0.989067
  constraint.normal_force: -0.812254
  constraint.friction+: -3.13545e-06
  constraint.friction-: -0.290341
  constraint.torso: 2.07612e-06
  constraint.contact_pull: 8.22054e-06
  constraint.reach: -0.4
  constraint.clearance: -6.15792e-07
  constraint.corner_current_back: -1.58594
  constraint.corner_target_near: -0.818954
  constraint.clearance_mid: -1.04586
  constraint.swing_descent: -7.26177
  constraint.touchdown_forward: -4.13783e-05
  constraint.impact_friction+: -0.696456
  constraint.impact_friction-: -0.281817
  constraint.liftoff: -0.177098
  constraint.speed_min: -0.569985
