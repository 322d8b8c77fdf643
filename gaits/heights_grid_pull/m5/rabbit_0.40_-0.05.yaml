format: rcbf-gait-1
model:
  file: models/rabbit.yaml
  load_mass: 5
  load_position: 0.23999999999999999
  rotor_inertia: false
  femur_length: 0.40000000000000002
  tibia_length: 0.40000000000000002
phase:
  theta_plus: -0.2257325678371172
  theta_minus: 0.29519993602400918
bezier:
  degree: 5
  coefficients:
    q31: [-0.25811861779392598, -0.090730065673640337, -0.11953127385838293, 0.30183823176064339, -0.064903993584621261, 0.016146008543494489]
    q32: [0.016146008543494489, 0.069661668744721322, -0.30139188684913915, -0.85640096890669848, -0.52679172019982112, -0.25811861779392598]
    q41: [0.13503606081944144, 0.032872347469242669, 0, 4.6502426441616309e-17, 0.50544620229320381, 0.6283718158668532]
    q42: [0.6283718158668532, 0.71869260288593884, 0.93203741279782892, 1.5630714338462226, 0.40787836973505731, 0.13503606081944144]
properties:
  dtheta_plus: 0.86659890499504422
  step_length: 0.39999999999999991
  step_height: -0.050000000000000003
  step_duration: 1.2079817955413037
  speed: 0.33113081792822679
  max_abs_torque: 44.919358009858485
  min_normal_force_mg: 0.88261505422845044
  max_friction_ratio: 0.4325663837289912
  swing_clearance_mid: 0.092419724378991708
  cost_of_transport: 0.21448842892717712
  torque_cost: 1005.9301350612038
  zero_dynamics_eigenvalue: 0.56468417958803363
  impact_friction_ratio: 0.15758552250643443
  liftoff_velocity: 0.4253818676838873
provenance:
  command: rcbf gait library --clearance-floor 0.06 --descent-rate 0.1 --speed-min 0.3 --friction 0.5 --torso-max 0.6 --reach-r1 0.5 --touchdown-forward 0 --contact-pull-mass 200 --step-first 0.3 --step-spacing 0.05 --step-count 8 --max-seconds 60 --height-min -0.2 --height-max 0.2 --height-spacing 0.05 --out gaits/heights_grid_pull --loads 0,5,10,15,20 (load 5 kg) (step 0.4 m, height -0.05 m, degree 5, started from rabbit_0.40.yaml)
  rcbf_version: 0.1.0
  git: 36f80cc-dirty
  date: 2026-12-22T13:41:53Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 1005.93
  max_constraint_violation: 3.26471e-06
  feasible: true
  evaluations: 970
  seconds: 0.247463
  nlopt_status: 3
  settings.step_length: 0.4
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
  constraint.periodicity: -2.00972e-06
  constraint.eigenvalue: -0.335316
  constraint.phase_velocity: -0.127493
  constraint.torque_q31: -0.910322
  constraint.torque_q32: -0.984215
  constraint.torque_q41: -0.931728
  constraint.torque_q42: -0.990814
  constraint.normal_force: -0.682615
  constraint.friction+: -0.0719115
  constraint.friction-: -0.336768
  constraint.torso: -0.900724
  constraint.contact_pull: 3.26471e-06
  constraint.reach: -0.4
  constraint.clearance: -4.7493e-10
  constraint.corner_previous_front: 1.33654e-09
  constraint.corner_current_front: -1.44458
  constraint.clearance_mid: -0.848394
  constraint.swing_descent: -4.90827
  constraint.touchdown_forward: 5.36234e-10
  constraint.impact_friction+: -0.64957
  constraint.impact_friction-: -0.33824
  constraint.liftoff: -0.319632
  constraint.speed_min: -0.103788
