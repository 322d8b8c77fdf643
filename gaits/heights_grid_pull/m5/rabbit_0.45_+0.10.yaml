format: rcbf-gait-1
model:
  file: models/rabbit.yaml
  load_mass: 5
  load_position: 0.23999999999999999
  rotor_inertia: false
  femur_length: 0.40000000000000002
  tibia_length: 0.40000000000000002
phase:
  theta_plus: -0.33974126405066807
  theta_minus: 0.27159224967089513
bezier:
  degree: 5
  coefficients:
    q31: [-1.1048856316535758, -1.7699625067491866, -0.69107402950252828, 0.40699676954083402, 0.37341442309410217, -0.093318395530220755]
    q32: [-0.093318395530220755, -0.8063659228362241, 0.97973467592225261, -1.5, -1.3650410812389278, -1.1048856316535758]
    q41: [0.96565343191987485, 1.1213169031392081, 0, 4.0614568076353659e-22, 1.1146258754152048e-21, 0.16518598711629112]
    q42: [0.16518598711629112, 0.39384996806352973, 1.8, 1.7503833907557722, 1.8, 0.96565343191987485]
properties:
  dtheta_plus: 0.49105870376095784
  step_length: 0.45000000000000001
  step_height: 0.10000000000000001
  step_duration: 1.382911048484432
  speed: 0.32540053859079848
  max_abs_torque: 87.960952357505903
  min_normal_force_mg: 0.90258177799188555
  max_friction_ratio: 0.35579785384776152
  swing_clearance_mid: 0.25508937518839414
  cost_of_transport: 0.60622975128133672
  torque_cost: 5297.0993607849077
  zero_dynamics_eigenvalue: 0.52117189688032228
  impact_friction_ratio: 0.16897220297820159
  liftoff_velocity: 0.13084875542605573
provenance:
  command: rcbf gait library --clearance-floor 0.06 --descent-rate 0.1 --speed-min 0.3 --friction 0.5 --torso-max 0.6 --reach-r1 0.5 --touchdown-forward 0 --contact-pull-mass 200 --step-first 0.3 --step-spacing 0.05 --step-count 8 --max-seconds 60 --height-min -0.2 --height-max 0.2 --height-spacing 0.05 --out gaits/heights_grid_pull --loads 0,5,10,15,20 (load 5 kg) (step 0.45 m, height 0.1 m, degree 5, started from rabbit_0.45_+0.05.yaml)
  rcbf_version: 0.1.0
  git: 36f80cc-dirty
  date: 2026-12-22T13:41:56Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 5297.1
  max_constraint_violation: 1.6813e-07
  feasible: true
  evaluations: 2363
  seconds: 0.584467
  nlopt_status: 3
  settings.step_length: 0.45
  settings.step_height: 0.1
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
  constraint.periodicity: 1.28342e-07
  constraint.eigenvalue: -0.378828
  constraint.phase_velocity: -0.779103
  constraint.torque_q31: -0.867689
  constraint.torque_q32: -0.850055
  constraint.torque_q41: -0.656128
  constraint.torque_q42: -0.977899
  constraint.normal_force: -0.702582
  constraint.friction+: -0.345335
  constraint.friction-: -0.205246
  constraint.torso: -8.05798e-08
  constraint.contact_pull: -0.529184
  constraint.reach: -4.75461e-06
  constraint.clearance: 1.6813e-07
  constraint.corner_current_back: -4.4021
  constraint.corner_target_near: -2.76455
  constraint.clearance_mid: -4.10179
  constraint.swing_descent: -20.2643
  constraint.touchdown_forward: -7.30602
  constraint.impact_friction+: -0.326401
  constraint.impact_friction-: -0.659622
  constraint.liftoff: -0.209405
  constraint.speed_min: -0.0846649
