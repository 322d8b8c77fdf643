format: rcbf-gait-1
model:
  file: models/rabbit.yaml
  load_mass: 0
  rotor_inertia: false
  femur_length: 0.40000000000000002
  tibia_length: 0.40000000000000002
phase:
  theta_plus: -0.40687638583123453
  theta_minus: 0.38768003936721757
bezier:
  degree: 5
  coefficients:
    q31: [-1.0999558438285262, -1.7182346779745252, -0.37009502151948659, 0.56112731684258998, 0.18436482045512959, 0.031285455921016114]
    q32: [0.031285455921016114, -0.4785392933708264, -0.27922635094849985, -1.33824828373752, -1.3854133363452326, -1.0999558438285262]
    q41: [0.69654470836487237, 1.0506262417582168, 1.302535502552141e-17, 0.025624125453336574, 1.3463588696607104e-18, 0.023174959262691874]
    q42: [0.023174959262691874, 0.15052631192964885, 1.8, 1.6671591614721364, 1.4151238997225164, 0.69654470836487237]
properties:
  dtheta_plus: 0.74315962714938399
  step_length: 0.60000000000000009
  step_height: 0.050000000000000003
  step_duration: 1.2309692719789964
  speed: 0.48742077780332899
  max_abs_torque: 60.121003238633612
  min_normal_force_mg: 0.67260005226858244
  max_friction_ratio: 0.29842320766413977
  swing_clearance_mid: 0.17249425983165018
  cost_of_transport: 0.31113496351648501
  torque_cost: 2014.9342351763753
  zero_dynamics_eigenvalue: 0.41875831368435684
  impact_friction_ratio: 0.077644072273008638
  liftoff_velocity: 0.2339151527335222
provenance:
  command: rcbf gait library --clearance-floor 0.06 --descent-rate 0.1 --speed-min 0.3 --friction 0.5 --torso-max 0.6 --reach-r1 0.5 --touchdown-forward 0 --contact-pull-mass 200 --step-first 0.3 --step-spacing 0.05 --step-count 8 --max-seconds 60 --height-min -0.2 --height-max 0.2 --height-spacing 0.05 --out gaits/heights_grid_pull --loads 0,5,10,15,20 (load 0 kg) (step 0.6 m, height 0.05 m, degree 5, started from rabbit_0.55_+0.05.yaml)
  rcbf_version: 0.1.0
  git: 36f80cc-dirty
  date: 2026-12-22T13:43:40Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 2014.93
  max_constraint_violation: 3.14477e-06
  feasible: true
  evaluations: 2125
  seconds: 0.517614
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
  constraint.periodicity: -3.14477e-06
  constraint.eigenvalue: -0.481242
  constraint.phase_velocity: -3.05927
  constraint.torque_q31: -0.83935
  constraint.torque_q32: -0.99146
  constraint.torque_q41: -0.963834
  constraint.torque_q42: -0.997114
  constraint.normal_force: -0.4726
  constraint.friction+: -0.135581
  constraint.friction-: -0.294373
  constraint.torso: -0.085319
  constraint.contact_pull: 1.83077e-06
  constraint.reach: -0.4
  constraint.clearance: -1.25761e-11
  constraint.corner_current_back: -2.85693
  constraint.corner_target_near: -2.10888
  constraint.clearance_mid: -2.44989
  constraint.swing_descent: -11.9422
  constraint.touchdown_forward: -4.89878e-11
  constraint.impact_friction+: -0.575911
  constraint.impact_friction-: -0.421089
  constraint.liftoff: -0.19637
  constraint.speed_min: -0.624781
