format: rcbf-gait-1
model:
  file: models/rabbit.yaml
  load_mass: 15
  load_position: 0.23999999999999999
  rotor_inertia: false
  femur_length: 0.40000000000000002
  tibia_length: 0.40000000000000002
phase:
  theta_plus: -0.26504367496177628
  theta_minus: 0.1527051581829848
bezier:
  degree: 5
  coefficients:
    q31: [-1.1341286391631213, -1.758654564181263, -0.52457230601067883, -0.28357653985914633, 0.0048840116339102894, -0.42810151088613907]
    q32: [-0.42810151088613907, -1.238100814348301, 1.3432112823163629, -1.5, -1.4999999999999996, -1.1341286391631213]
    q41: [1.0445100223339465, 1.3800150327784726, 2.276367164428042e-16, 1.055648691833562e-15, 6.6170213839505942e-17, 0.46795343206950396]
    q42: [0.46795343206950396, 1.2082613717701443, 1.8, 1.8000018, 1.7999999999999998, 1.0445100223339465]
properties:
  dtheta_plus: 0.2714957457131949
  step_length: 0.29999999999999993
  step_height: 0.10000000000000001
  step_duration: 1.000005217325558
  speed: 0.29999843481049865
  max_abs_torque: 106.80112958038418
  min_normal_force_mg: 0.96594824280128511
  max_friction_ratio: 0.23010401079212275
  swing_clearance_mid: 0.36911998826410281
  cost_of_transport: 1.380331872636817
  torque_cost: 15692.547324268406
  zero_dynamics_eigenvalue: 0.48359425761697838
  impact_friction_ratio: 0.25539474086384756
  liftoff_velocity: 0.09851927442690514
provenance:
  command: rcbf gait library --clearance-floor 0.06 --descent-rate 0.1 --speed-min 0.3 --friction 0.5 --torso-max 0.6 --reach-r1 0.5 --touchdown-forward 0 --contact-pull-mass 200 --step-first 0.3 --step-spacing 0.05 --step-count 8 --max-seconds 60 --height-min -0.2 --height-max 0.2 --height-spacing 0.05 --out gaits/heights_grid_pull --loads 0,5,10,15,20 (load 15 kg) (step 0.3 m, height 0.1 m, degree 5, started from gaits/heights_grid_pull/m10/rabbit_0.30_+0.10.yaml)
  rcbf_version: 0.1.0
  git: 36f80cc-dirty
  date: 2026-12-22T13:42:37Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 15692.5
  max_constraint_violation: 8.9518e-06
  feasible: true
  evaluations: 459
  seconds: 0.116608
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
  constraint.periodicity: 1.0356e-06
  constraint.eigenvalue: -0.416406
  constraint.phase_velocity: -0.842745
  constraint.torque_q31: -0.754185
  constraint.torque_q32: -0.921383
  constraint.torque_q41: -0.493046
  constraint.torque_q42: -0.986833
  constraint.normal_force: -0.765949
  constraint.friction+: -0.380552
  constraint.friction-: -0.482606
  constraint.torso: -0.0354916
  constraint.contact_pull: -0.117718
  constraint.reach: -0.190834
  constraint.clearance: 2.61881e-08
  constraint.corner_current_back: -4.82257
  constraint.corner_target_near: -1.85378
  constraint.clearance_mid: -6.3824
  constraint.swing_descent: -28.6145
  constraint.touchdown_forward: -10.0514
  constraint.impact_friction+: -0.236998
  constraint.impact_friction-: -0.731902
  constraint.liftoff: -0.220068
  constraint.speed_min: 8.9518e-06
