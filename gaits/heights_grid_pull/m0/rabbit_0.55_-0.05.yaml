format: rcbf-gait-1
model:
  file: models/rabbit.yaml
  load_mass: 0
  rotor_inertia: false
  femur_length: 0.40000000000000002
  tibia_length: 0.40000000000000002
phase:
  theta_plus: -0.26167850693797079
  theta_minus: 0.44322776275700687
bezier:
  degree: 5
  coefficients:
    q31: [-0.028283109651793314, -0.073042408192310698, 0.091931143438233442, 0.44750152606621124, 0.63925820871341577, 0.68282226834033222]
    q32: [0.68282226834033222, 0.60144343476820994, -0.10600411791403351, -0.95744747080753734, -0.056400998868601969, -0.028283109651793314]
    q41: [0.033428928973536456, 0.12343191321724339, 8.2314220124404301e-16, 1.8282821759869413e-15, 1.0588073717658896e-15, 0.021030712379240746]
    q42: [0.021030712379240746, 0.12866794366781983, 1.3052933059010152, 1.7999999999999814, 0, 0.033428928973536456]
properties:
  dtheta_plus: 0.96211409433534534
  step_length: 0.54999999999999993
  step_height: -0.050000000000000003
  step_duration: 1.1489534719139012
  speed: 0.47869649506678641
  max_abs_torque: 45.260642278767492
  min_normal_force_mg: 0.7964289345456731
  max_friction_ratio: 0.37552730690460462
  swing_clearance_mid: 0.094939594378828651
  cost_of_transport: 0.17135898510191361
  torque_cost: 917.0223173936439
  zero_dynamics_eigenvalue: 0.61275982727027933
  impact_friction_ratio: 0.23132271345150543
  liftoff_velocity: 0.46289540974537324
provenance:
  command: rcbf gait library --clearance-floor 0.06 --descent-rate 0.1 --speed-min 0.3 --friction 0.5 --torso-max 0.6 --reach-r1 0.5 --touchdown-forward 0 --contact-pull-mass 200 --step-first 0.3 --step-spacing 0.05 --step-count 8 --max-seconds 60 --height-min -0.2 --height-max 0.2 --height-spacing 0.05 --out gaits/heights_grid_pull --loads 0,5,10,15,20 (load 0 kg) (step 0.55 m, height -0.05 m, degree 5, started from rabbit_0.55.yaml)
  rcbf_version: 0.1.0
  git: 36f80cc-dirty
  date: 2026-12-22T13:43:38Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 917.021
  max_constraint_violation: 2.3366e-06
  feasible: true
  evaluations: 530
  seconds: 0.127682
  nlopt_status: 3
  settings.step_length: 0.55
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
  constraint.periodicity: -1.67734e-06
  constraint.eigenvalue: -0.28724
  constraint.phase_velocity: -1.38541
  constraint.torque_q31: -0.909239
  constraint.torque_q32: -0.976125
  constraint.torque_q41: -0.973191
  constraint.torque_q42: -0.990828
  constraint.normal_force: -0.596428
  constraint.friction+: -0.109383
  constraint.friction-: -0.318257
  constraint.torso: -0.525568
  constraint.contact_pull: 2.3366e-06
  constraint.reach: -0.4
  constraint.clearance: -0.0266847
  constraint.corner_previous_front: -0.0617481
  constraint.corner_current_front: -1.4895
  constraint.clearance_mid: -0.898792
  constraint.swing_descent: -4.35463
  constraint.touchdown_forward: -5.27723e-08
  constraint.impact_friction+: -0.712508
  constraint.impact_friction-: -0.261765
  constraint.liftoff: -0.335862
  constraint.speed_min: -0.59568
