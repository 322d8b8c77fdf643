format: rcbf-gait-1
model:
  file: models/rabbit.yaml
  load_mass: 10
  load_position: 0.23999999999999999
  rotor_inertia: false
  femur_length: 0.40000000000000002
  tibia_length: 0.40000000000000002
phase:
  theta_plus: -0.53980507725601479
  theta_minus: 0.37729300960708489
bezier:
  degree: 5
  coefficients:
    q31: [-1.5130047637343502, -2.2809151359273123, -0.2941481515617102, -0.1881611765457892, 0.098517289721766571, -0.10481331208341593]
    q32: [-0.10481331208341593, -0.52477303828874478, 1.3878856987707366, -1.4011655928734004, -1.5, -1.5130047637343502]
    q41: [1.0532721070907902, 1.7695150776154036, 0, 0, 1.3972656365268676e-10, 0.071085377515121062]
    q42: [0.071085377515121062, 0.20747319625604754, 1.7999999999344458, 1.7999999999662823, 1.2150019837385742, 1.0532721070907902]
properties:
  dtheta_plus: 0.56510401632530438
  step_length: 0.65000000000000002
  step_height: 0.14999999999999999
  step_duration: 706166.03429492633
  speed: 9.2046341573054355e-07
  max_abs_torque: 87.692959830572846
  min_normal_force_mg: 0.89953875903069092
  max_friction_ratio: 0.42389441612467949
  swing_clearance_mid: 0.28795476787213697
  cost_of_transport: 0.55507922482850147
  torque_cost: 1883598085.1601806
  zero_dynamics_eigenvalue: 0.33994329670549328
  impact_friction_ratio: 0.035613627667093126
  liftoff_velocity: 0.044948514867126477
provenance:
  command: rcbf gait library --clearance-floor 0.06 --descent-rate 0.1 --speed-min 0.3 --friction 0.5 --torso-max 0.6 --reach-r1 0.5 --touchdown-forward 0 --contact-pull-mass 200 --step-first 0.3 --step-spacing 0.05 --step-count 8 --max-seconds 60 --height-min -0.2 --height-max 0.2 --height-spacing 0.05 --out gaits/heights_grid_pull --loads 0,5,10,15,20 (load 10 kg) (step 0.65 m, height 0.15 m, degree 5, started from rabbit_0.65_+0.10.yaml)
  rcbf_version: 0.1.0
  git: 36f80cc-dirty
  date: 2026-12-22T13:41:31Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 3.75245e+08
  max_constraint_violation: 7.36769
  feasible: false
  evaluations: 979
  seconds: 0.290342
  nlopt_status: "stopped: nlopt roundoff-limited"
  settings.step_length: 0.65
  settings.step_height: 0.15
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
  constraint.periodicity: -0.401733
  constraint.eigenvalue: -0.560057
  constraint.phase_velocity: 7.36769
  constraint.torque_q31: -0.596198
  constraint.torque_q32: -0.725476
  constraint.torque_q41: -0.0269518
  constraint.torque_q42: -0.959681
  constraint.normal_force: -0.609688
  constraint.friction+: -0.307862
  constraint.friction-: 0.0229271
  constraint.torso: 0.0422221
  constraint.contact_pull: 0.00202233
  constraint.reach: -0.4
  constraint.clearance: 0.101548
  constraint.corner_current_back: -3.63745
  constraint.corner_target_near: -0.475687
  constraint.clearance_mid: -4.7591
  constraint.swing_descent: -8.50442
  constraint.touchdown_forward: 7.3503e-09
  constraint.impact_friction+: -0.535274
  constraint.impact_friction-: -0.464092
  constraint.liftoff: -0.0526739
  constraint.speed_min: 0.999992
