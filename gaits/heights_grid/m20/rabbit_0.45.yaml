format: rcbf-gait-1
model:
  file: models/rabbit.yaml
  load_mass: 20
  load_position: 0.23999999999999999
  rotor_inertia: false
  femur_length: 0.40000000000000002
  tibia_length: 0.40000000000000002
phase:
  theta_plus: -0.26655362238989583
  theta_minus: 0.30704320008437119
bezier:
  degree: 5
  coefficients:
    q31: [-0.52626468589335407, -0.3732317633213712, -0.13551239561521894, 0.18214318255004855, 0.03059112067505269, 0.192886172726802]
    q32: [0.192886172726802, 0.15371426677594538, 0.15937518529377645, -0.13586508981665119, -1.0640439633942191, -0.52626468589335407]
    q41: [0.30900606023423316, 0.086763305427809884, 9.884874494457685e-19, 0, 0, 0.017897987942455087]
    q42: [0.017897987942455087, 0.13453985561218781, 0.93544655403240229, 0.88785821493836736, 1.7563432636917846, 0.30900606023423316]
properties:
  dtheta_plus: 0.81628936205478253
  step_length: 0.45000000000000007
  step_duration: 1.1029775906403765
  speed: 0.40798653011502717
  max_abs_torque: 55.127486430697751
  min_normal_force_mg: 0.9022203703382834
  max_friction_ratio: 0.33882169351081359
  swing_clearance_mid: 0.11917259501163818
  cost_of_transport: 0.25654701634784888
  torque_cost: 500.58603879412055
  zero_dynamics_eigenvalue: 0.62327544211210417
  impact_friction_ratio: 0.38957149395871382
  liftoff_velocity: 0.42490598924283346
provenance:
  command: rcbf gait library --clearance-floor 0.06 --descent-rate 0.1 --speed-min 0.3 --friction 0.5 --torso-max 0.6 --reach-r1 0.5 --step-first 0.3 --step-spacing 0.05 --step-count 8 --max-seconds 60 --height-min -0.2 --height-max 0.2 --height-spacing 0.05 --out gaits/heights_grid --loads 0,5,10,15,20 (load 20 kg) (step 0.45 m, degree 5, built-in initial guess)
  rcbf_version: 0.1.0
  git: 1323ce1-dirty
  date: 2026-12-22T11:15:10Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 500.579
  max_constraint_violation: 9.56829e-06
  feasible: true
  evaluations: 4250
  seconds: 0.655412
  nlopt_status: 3
  settings.step_length: 0.45
  settings.speed: free
  settings.reach_R1: 0.5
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
  constraint.periodicity: -9.56829e-06
  constraint.eigenvalue: -0.276725
  constraint.phase_velocity: -1.52816
  constraint.torque_q31: -0.973436
  constraint.torque_q32: -0.940646
  constraint.torque_q41: -0.991516
  constraint.torque_q42: -0.864928
  constraint.normal_force: -0.702212
  constraint.friction+: -0.145416
  constraint.friction-: -0.432645
  constraint.torso: -0.786697
  constraint.reach: -0.4
  constraint.clearance: -0.0660574
  constraint.clearance_mid: -1.38345
  constraint.swing_descent: -4.51512
  constraint.impact_friction+: -0.828894
  constraint.impact_friction-: -0.102896
  constraint.liftoff: -0.316029
  constraint.speed_min: -0.360035
