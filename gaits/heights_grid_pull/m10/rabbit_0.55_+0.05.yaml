format: rcbf-gait-1
model:
  file: models/rabbit.yaml
  load_mass: 10
  load_position: 0.23999999999999999
  rotor_inertia: false
  femur_length: 0.40000000000000002
  tibia_length: 0.40000000000000002
phase:
  theta_plus: -0.40036167470775863
  theta_minus: 0.31727052245602577
bezier:
  degree: 5
  coefficients:
    q31: [-1.0782095416019919, -1.377554449825984, -0.74982818028484111, 0.69725104576205232, -0.15530384004983569, -0.1084138718982568]
    q32: [-0.1084138718982568, -0.33782702457386882, -0.46603528463936111, -0.97803129063480809, -1.5, -1.0782095416019919]
    q41: [0.54102000484432478, 0.83624656962525612, 0, 0, 1.5670109524204556e-20, 0.036693059764423226]
    q42: [0.036693059764423226, 0.17641892908553539, 1.8, 1.7999969326245719, 1.1613454400529659, 0.54102000484432478]
properties:
  dtheta_plus: 0.8038898616379655
  step_length: 0.55000000000000004
  step_height: 0.050000000000000003
  step_duration: 1.3267176111298074
  speed: 0.41455694519019054
  max_abs_torque: 63.396328317656746
  min_normal_force_mg: 0.81232355493849806
  max_friction_ratio: 0.49999998559878406
  swing_clearance_mid: 0.17493526560557132
  cost_of_transport: 0.31511869147866706
  torque_cost: 2304.2761263768671
  zero_dynamics_eigenvalue: 0.49036117280360259
  impact_friction_ratio: 0.13969888413270287
  liftoff_velocity: 0.27389747353084393
provenance:
  command: rcbf gait library --clearance-floor 0.06 --descent-rate 0.1 --speed-min 0.3 --friction 0.5 --torso-max 0.6 --reach-r1 0.5 --touchdown-forward 0 --contact-pull-mass 200 --step-first 0.3 --step-spacing 0.05 --step-count 8 --max-seconds 60 --height-min -0.2 --height-max 0.2 --height-spacing 0.05 --out gaits/heights_grid_pull --loads 0,5,10,15,20 (load 10 kg) (step 0.55 m, height 0.05 m, degree 5, started from rabbit_0.55.yaml)
  rcbf_version: 0.1.0
  git: 36f80cc-dirty
  date: 2026-12-22T13:41:19Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 2304.27
  max_constraint_violation: 1.33712e-06
  feasible: true
  evaluations: 4199
  seconds: 1.02986
  nlopt_status: 3
  settings.step_length: 0.55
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
  constraint.periodicity: -1.29624e-06
  constraint.eigenvalue: -0.409639
  constraint.phase_velocity: -1.68951
  constraint.torque_q31: -0.821738
  constraint.torque_q32: -0.924483
  constraint.torque_q41: -0.940966
  constraint.torque_q42: -0.992067
  constraint.normal_force: -0.612323
  constraint.friction+: 2.60459e-07
  constraint.friction-: -0.291285
  constraint.torso: -0.119256
  constraint.contact_pull: 1.33712e-06
  constraint.reach: -0.4
  constraint.clearance: -5.75928e-12
  constraint.corner_current_back: -3.2096
  constraint.corner_target_near: -1.19492
  constraint.clearance_mid: -2.49871
  constraint.swing_descent: -9.74344
  constraint.touchdown_forward: -1.76628e-10
  constraint.impact_friction+: -0.633547
  constraint.impact_friction-: -0.356836
  constraint.liftoff: -0.213015
  constraint.speed_min: -0.381875
