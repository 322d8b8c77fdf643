format: rcbf-gait-1
model:
  file: models/rabbit.yaml
  load_mass: 20
  load_position: 0.23999999999999999
  rotor_inertia: false
  femur_length: 0.40000000000000002
  tibia_length: 0.40000000000000002
phase:
  theta_plus: -0.26655395256057912
  theta_minus: 0.30704280578845483
bezier:
  degree: 5
  coefficients:
    q31: [-0.52626651328034013, -0.37321833520220132, -0.1355196552684709, 0.18214710041404311, 0.030581059986878954, 0.19288385842558431]
    q32: [0.19288385842558431, 0.15372230764669578, 0.15937731457464746, -0.13587284738573799, -1.0640549594029143, -0.52626651328034013]
    q41: [0.3090031801645442, 0.086748977332120919, 0, 8.9505971536361917e-18, 2.3039296165316969e-19, 0.017895953450763242]
    q42: [0.017895953450763242, 0.13453561073925788, 0.93544682173563465, 0.88785859399210276, 1.7563330722792139, 0.3090031801645442]
properties:
  dtheta_plus: 0.81630060235005153
  step_length: 0.4499999999999999
  step_duration: 1.103002647489254
  speed: 0.40797726190805361
  max_abs_torque: 55.130537440156715
  min_normal_force_mg: 0.90216909171742299
  max_friction_ratio: 0.33885441258510063
  swing_clearance_mid: 0.11917177055526246
  cost_of_transport: 0.25655120902605827
  torque_cost: 500.58405738621792
  zero_dynamics_eigenvalue: 0.62327134504364967
  impact_friction_ratio: 0.38956783180023807
  liftoff_velocity: 0.42491499588443632
provenance:
  command: rcbf gait library --clearance-floor 0.06 --descent-rate 0.1 --speed-min 0.3 --friction 0.5 --torso-max 0.6 --reach-r1 0.5 --step-first 0.35 --step-spacing 0.05 --step-count 7 --max-seconds 60 --height-min -0.2 --height-max 0.2 --height-spacing 0.05 --out gaits/heights_grid/m20 --fallback gaits/heights_grid/m15 (step 0.45 m, degree 5, built-in initial guess)
  rcbf_version: 0.1.0
  git: 62c4aaf-dirty
  date: 2026-12-22T10:58:58Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 500.577
  max_constraint_violation: 9.9616e-06
  feasible: true
  evaluations: 4250
  seconds: 0.714932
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
  constraint.periodicity: -9.9616e-06
  constraint.eigenvalue: -0.276729
  constraint.phase_velocity: -1.52793
  constraint.torque_q31: -0.973438
  constraint.torque_q32: -0.940642
  constraint.torque_q41: -0.991516
  constraint.torque_q42: -0.864913
  constraint.normal_force: -0.70216
  constraint.friction+: -0.145379
  constraint.friction-: -0.43263
  constraint.torso: -0.786697
  constraint.reach: -0.4
  constraint.clearance: -0.0660589
  constraint.clearance_mid: -1.38344
  constraint.swing_descent: -4.51512
  constraint.impact_friction+: -0.828891
  constraint.impact_friction-: -0.1029
  constraint.liftoff: -0.316031
  constraint.speed_min: -0.360008
