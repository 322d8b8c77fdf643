format: rcbf-gait-1
model:
  file: models/rabbit.yaml
  load_mass: 5
  load_position: 0.23999999999999999
  rotor_inertia: false
  femur_length: 0.40000000000000002
  tibia_length: 0.40000000000000002
phase:
  theta_plus: -0.27593662847130562
  theta_minus: 0.46028044232399634
bezier:
  degree: 5
  coefficients:
    q31: [-0.13622221703209919, -0.14007343086190549, -0.25370639130313793, 0.79906526773418318, 0.18370476655989706, 0.24224016728558573]
    q32: [0.24224016728558573, 0.21088704708384781, -0.84685014942935388, -0.10174097488223746, -0.20214652803733771, -0.13622221703209919]
    q41: [0.012971906525258661, 0.023450222925631772, 9.2996157174930151e-17, 2.0192747439410116e-14, 0.64945092634334023, 0.72848127948049279]
    q42: [0.72848127948049279, 0.71919703752568209, 1.7999999999982825, 0.901573447223321, 5.5660262563236454e-16, 0.012971906525258661]
properties:
  dtheta_plus: 0.89929121098357134
  step_length: 0.54999999999999982
  step_height: -0.10000000000000001
  step_duration: 1.480727394541574
  speed: 0.37143906571018576
  max_abs_torque: 54.707927102425543
  min_normal_force_mg: 0.91669680579893165
  max_friction_ratio: 0.49999798396388379
  swing_clearance_mid: 0.089792612461721488
  cost_of_transport: 0.19981643457393614
  torque_cost: 1657.7296586212924
  zero_dynamics_eigenvalue: 0.53369407431721672
  impact_friction_ratio: 0.25705343442314293
  liftoff_velocity: 0.41139910093262355
provenance:
  command: rcbf gait library --clearance-floor 0.06 --descent-rate 0.1 --speed-min 0.3 --friction 0.5 --torso-max 0.6 --reach-r1 0.5 --touchdown-forward 0 --contact-pull-mass 200 --step-first 0.3 --step-spacing 0.05 --step-count 8 --max-seconds 60 --height-min -0.2 --height-max 0.2 --height-spacing 0.05 --out gaits/heights_grid_pull --loads 0,5,10,15,20 (load 5 kg) (step 0.55 m, height -0.1 m, degree 5, started from rabbit_0.55_-0.05.yaml)
  rcbf_version: 0.1.0
  git: 36f80cc-dirty
  date: 2026-12-22T13:42:12Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 1657.73
  max_constraint_violation: 5.58187e-06
  feasible: true
  evaluations: 511
  seconds: 0.127484
  nlopt_status: 3
  settings.step_length: 0.55
  settings.step_height: -0.1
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
  constraint.periodicity: 3.7687e-07
  constraint.eigenvalue: -0.366306
  constraint.phase_velocity: -0.0195843
  constraint.torque_q31: -0.93557
  constraint.torque_q32: -0.975831
  constraint.torque_q41: -0.868109
  constraint.torque_q42: -0.987715
  constraint.normal_force: -0.718471
  constraint.friction+: -2.19241e-06
  constraint.friction-: -0.364336
  constraint.torso: -0.572682
  constraint.contact_pull: 5.58187e-06
  constraint.reach: -0.4
  constraint.clearance: 1.33183e-08
  constraint.corner_previous_front: -5.47868e-08
  constraint.corner_current_front: -1.473
  constraint.clearance_mid: -0.795852
  constraint.swing_descent: -4.80349
  constraint.touchdown_forward: 1.42656e-07
  constraint.impact_friction+: -0.733217
  constraint.impact_friction-: -0.235297
  constraint.liftoff: -0.25669
  constraint.speed_min: -0.238122
