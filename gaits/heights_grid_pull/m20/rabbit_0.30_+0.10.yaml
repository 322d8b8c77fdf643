format: rcbf-gait-1
model:
  file: models/rabbit.yaml
  load_mass: 20
  load_position: 0.23999999999999999
  rotor_inertia: false
  femur_length: 0.40000000000000002
  tibia_length: 0.40000000000000002
phase:
  theta_plus: -0.26521801864907824
  theta_minus: 0.1525959412082438
bezier:
  degree: 5
  coefficients:
    q31: [-1.125176032720294, -1.7257314201131511, -0.53933361223581122, -0.26253845429272699, -0.014487234900456234, -0.4194997049857575]
    q32: [-0.4194997049857575, -1.1993305780830226, 1.5, -1.5, -1.4999970000014993, -1.125176032720294]
    q41: [1.0448248778046343, 1.4063039144886211, 5.5202365370336272e-16, 0, 1.5094127120071632e-17, 0.46910014205020573]
    q42: [0.46910014205020573, 1.2292191123061251, 1.7999999999999996, 1.8, 1.8, 1.0448248778046343]
properties:
  dtheta_plus: 0.2739316730038035
  step_length: 0.30000000000000004
  step_height: 0.10000000000000001
  step_duration: 0.99999938408352507
  speed: 0.30000018477505636
  max_abs_torque: 119.52611755402484
  min_normal_force_mg: 1.047385738503918
  max_friction_ratio: 0.2301087827374112
  swing_clearance_mid: 0.38749774843818185
  cost_of_transport: 1.4866029640346126
  torque_cost: 18917.65497781862
  zero_dynamics_eigenvalue: 0.48372123727541211
  impact_friction_ratio: 0.2410489042688819
  liftoff_velocity: 0.090661159454321294
provenance:
  command: rcbf gait library --clearance-floor 0.06 --descent-rate 0.1 --speed-min 0.3 --friction 0.5 --torso-max 0.6 --reach-r1 0.5 --touchdown-forward 0 --contact-pull-mass 200 --step-first 0.3 --step-spacing 0.05 --step-count 8 --max-seconds 60 --height-min -0.2 --height-max 0.2 --height-spacing 0.05 --out gaits/heights_grid_pull --loads 0,5,10,15,20 (load 20 kg) (step 0.3 m, height 0.1 m, degree 5, started from gaits/heights_grid_pull/m15/rabbit_0.30_+0.10.yaml)
  rcbf_version: 0.1.0
  git: 36f80cc-dirty
  date: 2026-12-22T13:43:56Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 18917.6
  max_constraint_violation: 9.35352e-07
  feasible: true
  evaluations: 272
  seconds: 0.045082
  nlopt_status: 3
  settings.step_length: 0.3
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
  constraint.periodicity: 4.53628e-07
  constraint.eigenvalue: -0.416279
  constraint.phase_velocity: -0.875962
  constraint.torque_q31: -0.727781
  constraint.torque_q32: -0.906608
  constraint.torque_q41: -0.365045
  constraint.torque_q42: -0.984934
  constraint.normal_force: -0.847386
  constraint.friction+: -0.441113
  constraint.friction-: -0.538881
  constraint.torso: -0.0687395
  constraint.contact_pull: -0.150866
  constraint.reach: -0.230781
  constraint.clearance: 3.51481e-07
  constraint.corner_current_back: -4.81415
  constraint.corner_target_near: -1.78487
  constraint.clearance_mid: -6.74995
  constraint.swing_descent: -28.2116
  constraint.touchdown_forward: -8.49206
  constraint.impact_friction+: -0.251741
  constraint.impact_friction-: -0.720415
  constraint.liftoff: -0.197374
  constraint.speed_min: 9.35352e-07
