format: rcbf-gait-1
model:
  file: models/rabbit.yaml
  load_mass: 10
  load_position: 0.23999999999999999
  rotor_inertia: false
  femur_length: 0.40000000000000002
  tibia_length: 0.40000000000000002
phase:
  theta_plus: -0.25629687217887015
  theta_minus: 0.38959653640776409
bezier:
  degree: 5
  coefficients:
    q31: [-0.18397541822464919, -0.0363430550406382, -0.080800521725472627, 0.16931865566689694, 0.097125142691408414, 0.25800689690869]
    q32: [0.25800689690869, 0.36548178331354764, -0.35857679117992008, -0.91897189720062011, -0.35613866421921558, -0.18397541822464919]
    q41: [0.011345367188289173, 0.028470293383694549, 0, 0, 0.36404657024355436, 0.41916755409487927]
    q42: [0.41916755409487927, 0.46258981405611271, 1.1892089700040238, 1.1606976079782874, 4.0693933740022407e-15, 0.011345367188289173]
properties:
  dtheta_plus: 1.0469449894642902
  step_length: 0.49999999999999989
  step_height: -0.050000000000000003
  step_duration: 1.2810119303697518
  speed: 0.39031642730733951
  max_abs_torque: 36.077798284817341
  min_normal_force_mg: 0.98090948442174053
  max_friction_ratio: 0.43809122772580622
  swing_clearance_mid: 0.063988738817175983
  cost_of_transport: 0.16202015501302633
  torque_cost: 785.13948591948065
  zero_dynamics_eigenvalue: 0.55622764818533554
  impact_friction_ratio: 0.2404198778124419
  liftoff_velocity: 0.48520373666048178
provenance:
  command: rcbf gait library --clearance-floor 0.06 --descent-rate 0.1 --speed-min 0.3 --friction 0.5 --torso-max 0.6 --reach-r1 0.5 --touchdown-forward 0 --contact-pull-mass 200 --step-first 0.3 --step-spacing 0.05 --step-count 8 --max-seconds 60 --height-min -0.2 --height-max 0.2 --height-spacing 0.05 --out gaits/heights_grid_pull --loads 0,5,10,15,20 (load 10 kg) (step 0.5 m, height -0.05 m, degree 5, started from rabbit_0.50.yaml)
  rcbf_version: 0.1.0
  git: 36f80cc-dirty
  date: 2026-12-22T13:41:16Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 785.138
  max_constraint_violation: 2.7263e-06
  feasible: true
  evaluations: 581
  seconds: 0.145819
  nlopt_status: 3
  settings.step_length: 0.5
  settings.step_height: -0.05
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
  constraint.periodicity: -1.75706e-06
  constraint.eigenvalue: -0.343772
  constraint.phase_velocity: -0.205272
  constraint.torque_q31: -0.964852
  constraint.torque_q32: -0.954124
  constraint.torque_q41: -0.942464
  constraint.torque_q42: -0.991151
  constraint.normal_force: -0.782167
  constraint.friction+: -0.0715984
  constraint.friction-: -0.351572
  constraint.torso: -0.866197
  constraint.contact_pull: 2.7263e-06
  constraint.reach: -0.4
  constraint.clearance: 7.55328e-10
  constraint.corner_previous_front: -9.52031e-10
  constraint.corner_current_front: -0.922168
  constraint.clearance_mid: -0.279775
  constraint.swing_descent: -4.16006
  constraint.touchdown_forward: 7.19204e-09
  constraint.impact_friction+: -0.719906
  constraint.impact_friction-: -0.252388
  constraint.liftoff: -0.309305
  constraint.speed_min: -0.301075
