format: rcbf-gait-1
model:
  file: models/rabbit.yaml
  load_mass: 15
  load_position: 0.23999999999999999
  rotor_inertia: false
  femur_length: 0.40000000000000002
  tibia_length: 0.40000000000000002
phase:
  theta_plus: -0.21554655443509191
  theta_minus: 0.30331809373506602
bezier:
  degree: 5
  coefficients:
    q31: [-0.18540896472588411, -0.081980334205825067, -0.057570491920426868, 0.13747682191686997, -0.0050368124652666237, 0.056937236284277874]
    q32: [0.056937236284277874, 0.063569636664125836, -0.5518324038264697, -0.77650114997418285, -0.34479584730253332, -0.18540896472588411]
    q41: [0.028732922728207991, 0.039770966050666989, 0, 3.2610768469290563e-20, 0.41486466402359978, 0.58176981704819986]
    q42: [0.58176981704819986, 0.75394120718782487, 1.4444869289798965, 0.71483299180565474, 0, 0.028732922728207991]
properties:
  dtheta_plus: 0.79628220320410736
  step_length: 0.40000000000000002
  step_height: -0.050000000000000003
  step_duration: 1.2347602496234
  speed: 0.32394952795249071
  max_abs_torque: 41.090236247928566
  min_normal_force_mg: 1.0570693074491309
  max_friction_ratio: 0.36973429119995393
  swing_clearance_mid: 0.064988521311225067
  cost_of_transport: 0.20129431849052593
  torque_cost: 1148.3302020907236
  zero_dynamics_eigenvalue: 0.56156731381924618
  impact_friction_ratio: 0.16245047385761541
  liftoff_velocity: 0.43417083884128238
provenance:
  command: rcbf gait library --clearance-floor 0.06 --descent-rate 0.1 --speed-min 0.3 --friction 0.5 --torso-max 0.6 --reach-r1 0.5 --touchdown-forward 0 --contact-pull-mass 200 --step-first 0.3 --step-spacing 0.05 --step-count 8 --max-seconds 60 --height-min -0.2 --height-max 0.2 --height-spacing 0.05 --out gaits/heights_grid_pull --loads 0,5,10,15,20 (load 15 kg) (step 0.4 m, height -0.05 m, degree 5, started from rabbit_0.40.yaml)
  rcbf_version: 0.1.0
  git: 36f80cc-dirty
  date: 2026-12-22T13:42:45Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 1148.33
  max_constraint_violation: 2.23022e-06
  feasible: true
  evaluations: 3655
  seconds: 0.58189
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
  constraint.periodicity: 2.42327e-07
  constraint.eigenvalue: -0.338433
  constraint.phase_velocity: -1.06716e-05
  constraint.torque_q31: -0.966279
  constraint.torque_q32: -0.972074
  constraint.torque_q41: -0.92496
  constraint.torque_q42: -0.994537
  constraint.normal_force: -0.86061
  constraint.friction+: -0.164227
  constraint.friction-: -0.495618
  constraint.torso: -0.925827
  constraint.contact_pull: 8.3019e-08
  constraint.reach: -0.213678
  constraint.clearance: 2.23022e-06
  constraint.corner_previous_front: -0.040585
  constraint.corner_current_front: -1.04759
  constraint.clearance_mid: -0.29977
  constraint.swing_descent: -5.21236
  constraint.touchdown_forward: -3.18751
  constraint.impact_friction+: -0.653879
  constraint.impact_friction-: -0.333182
  constraint.liftoff: -0.340813
  constraint.speed_min: -0.0798298
