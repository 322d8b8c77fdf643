format: rcbf-gait-1
model:
  file: models/rabbit.yaml
  load_mass: 20
  load_position: 0.23999999999999999
  rotor_inertia: false
  femur_length: 0.40000000000000002
  tibia_length: 0.40000000000000002
phase:
  theta_plus: -0.33911177947873278
  theta_minus: 0.24544978268915865
bezier:
  degree: 5
  coefficients:
    q31: [-0.9502249614845486, -1.0625432273532991, -0.36771124322007215, 0.3201602828612975, -0.19062194372827818, -0.13213683797731854]
    q32: [-0.13213683797731854, -0.32890166208811056, 0.034328751462713782, -0.75878991029433296, -1.4999999999999998, -0.9502249614845486]
    q41: [0.55854363394882045, 0.62309724149478263, 5.0449753500543038e-16, 0, 3.1962195341577945e-16, 0.091490511270143085]
    q42: [0.091490511270143085, 0.29645759084819984, 1.8, 1.8, 1.7999999999999996, 0.55854363394882045]
properties:
  dtheta_plus: 0.69393658966618599
  step_length: 0.45000000000000001
  step_height: 0.050000000000000003
  step_duration: 1.3307829627361694
  speed: 0.33814679974168971
  max_abs_torque: 64.985427956143909
  min_normal_force_mg: 1.0884014108164
  max_friction_ratio: 0.34877642013273213
  swing_clearance_mid: 0.23689244792966602
  cost_of_transport: 0.37881647901606591
  torque_cost: 2725.7151940819708
  zero_dynamics_eigenvalue: 0.57974866212158049
  impact_friction_ratio: 0.26892029179153915
  liftoff_velocity: 0.27760271891642763
provenance:
  command: rcbf gait library --clearance-floor 0.06 --descent-rate 0.1 --speed-min 0.3 --friction 0.5 --torso-max 0.6 --step-first 0.35 --step-spacing 0.05 --step-count 7 --max-seconds 60 --height-min -0.2 --height-max 0.2 --height-spacing 0.05 --out gaits/heights_grid/m20 (step 0.45 m, height 0.05 m, degree 5, started from rabbit_0.45.yaml)
  rcbf_version: 0.1.0
  git: 5f7d850-dirty
  date: 2026-12-22T10:33:45Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 2725.71
  max_constraint_violation: 2.46895e-06
  feasible: true
  evaluations: 1056
  seconds: 0.179317
  nlopt_status: 3
  settings.step_length: 0.45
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
  constraint.periodicity: -2.46895e-06
  constraint.eigenvalue: -0.320251
  constraint.phase_velocity: -0.272414
  constraint.torque_q31: -0.814135
  constraint.torque_q32: -0.924538
  constraint.torque_q41: -0.87942
  constraint.torque_q42: -0.978307
  constraint.normal_force: -0.8884
  constraint.friction+: -0.164591
  constraint.friction-: -0.461846
  constraint.torso: -0.354474
  constraint.clearance: -1.43364e-09
  constraint.corner_current_back: -4.3426
  constraint.corner_target_near: -7.70064e-10
  constraint.clearance_mid: -3.73785
  constraint.swing_descent: -10.8474
  constraint.impact_friction+: -0.742539
  constraint.impact_friction-: -0.223152
  constraint.liftoff: -0.252153
  constraint.speed_min: -0.127185
