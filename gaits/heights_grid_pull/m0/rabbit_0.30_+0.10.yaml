format: rcbf-gait-1
model:
  file: models/rabbit.yaml
  load_mass: 0
  rotor_inertia: false
  femur_length: 0.40000000000000002
  tibia_length: 0.40000000000000002
phase:
  theta_plus: -0.26168996228409813
  theta_minus: 0.15734104092037185
bezier:
  degree: 5
  coefficients:
    q31: [-1.1030741711222447, -1.9829313214578943, -0.11048839196937675, -0.84898916013663761, 0.25855194145341193, -0.39926006533715752]
    q32: [-0.39926006533715752, -1.4966642039169895, 0.7049391273763379, -1.5, -1.344475192143765, -1.1030741711222447]
    q41: [1.0626596742289172, 1.3282547104464408, 0, 0.71602885467935729, 9.9999999999999995e-07, 0.49309346906768281]
    q42: [0.49309346906768281, 1.209128119505694, 1.8, 1.8, 1.8, 1.0626596742289172]
properties:
  dtheta_plus: 0.23779659204003575
  step_length: 0.3000000000000001
  step_height: 0.10000000000000001
  step_duration: 0.99998701852128402
  speed: 0.3000038944941712
  max_abs_torque: 63.742471455311318
  min_normal_force_mg: 0.64673001365350491
  max_friction_ratio: 0.2166373515070763
  swing_clearance_mid: 0.2757715237806414
  cost_of_transport: 1.0079503890552932
  torque_cost: 8282.2267572154215
  zero_dynamics_eigenvalue: 0.49223577139034458
  impact_friction_ratio: 0.33006700223633395
  liftoff_velocity: 0.12234058168416609
provenance:
  command: rcbf gait library --clearance-floor 0.06 --descent-rate 0.1 --speed-min 0.3 --friction 0.5 --torso-max 0.6 --reach-r1 0.5 --touchdown-forward 0 --contact-pull-mass 200 --step-first 0.3 --step-spacing 0.05 --step-count 8 --max-seconds 60 --height-min -0.2 --height-max 0.2 --height-spacing 0.05 --out gaits/heights_grid_pull --loads 0,5,10,15,20 (load 0 kg) (step 0.3 m, height 0.1 m, degree 5, started from rabbit_0.30_+0.05.yaml)
  rcbf_version: 0.1.0
  git: 36f80cc-dirty
  date: 2026-12-22T13:43:18Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 8282.16
  max_constraint_violation: 5.1838e-06
  feasible: true
  evaluations: 2005
  seconds: 0.493715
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
  constraint.periodicity: 2.00075e-06
  constraint.eigenvalue: -0.407764
  constraint.phase_velocity: -0.413675
  constraint.torque_q31: -0.826692
  constraint.torque_q32: -0.95002
  constraint.torque_q41: -0.823161
  constraint.torque_q42: -0.994967
  constraint.normal_force: -0.44673
  constraint.friction+: -0.217569
  constraint.friction-: -0.257099
  constraint.torso: -1.24402e-07
  constraint.contact_pull: 5.1838e-06
  constraint.reach: 1.66786e-06
  constraint.clearance: 3.50373e-07
  constraint.corner_current_back: -4.66605
  constraint.corner_target_near: -2.07634
  constraint.clearance_mid: -4.51543
  constraint.swing_descent: -30.944
  constraint.touchdown_forward: -17.8634
  constraint.impact_friction+: -0.16137
  constraint.impact_friction-: -0.78824
  constraint.liftoff: -0.32622
  constraint.speed_min: -2.47508e-06
