format: rcbf-gait-1
model:
  file: models/rabbit.yaml
  load_mass: 0
  rotor_inertia: false
  femur_length: 0.40000000000000002
  tibia_length: 0.40000000000000002
phase:
  theta_plus: -0.35890705022197145
  theta_minus: 0.29362559839731178
bezier:
  degree: 5
  coefficients:
    q31: [-1.0145093055101468, -1.2357033794146026, -0.88987535065491397, 0.87853702212377305, -0.040489187639545621, -0.077789950436033428]
    q32: [-0.077789950436033428, -0.35414136388368106, -0.90696007577372262, -0.94768923637171554, -1.4362754090658572, -1.0145093055101468]
    q41: [0.59910171076354635, 0.64858985930731694, 0, 2.5049293197502396e-17, 3.4913878621980436e-17, 0.030728297853885939]
    q42: [0.030728297853885939, 0.14620857041445046, 1.8, 1.8, 1.3781591225233325, 0.59910171076354635]
properties:
  dtheta_plus: 0.76878719638021709
  step_length: 0.49999999999999994
  step_height: 0.050000000000000003
  step_duration: 1.2438488023656036
  speed: 0.40197811747623913
  max_abs_torque: 45.067915438478096
  min_normal_force_mg: 0.62356372184385811
  max_friction_ratio: 0.46781463799265804
  swing_clearance_mid: 0.18288355473601703
  cost_of_transport: 0.24786264129530539
  torque_cost: 1344.9898140972607
  zero_dynamics_eigenvalue: 0.49310167082657663
  impact_friction_ratio: 0.078969340006347727
  liftoff_velocity: 0.32595393584432897
provenance:
  command: rcbf gait library --clearance-floor 0.06 --descent-rate 0.1 --speed-min 0.3 --friction 0.5 --torso-max 0.6 --reach-r1 0.5 --touchdown-forward 0 --contact-pull-mass 200 --step-first 0.3 --step-spacing 0.05 --step-count 8 --max-seconds 60 --height-min -0.2 --height-max 0.2 --height-spacing 0.05 --out gaits/heights_grid_pull --loads 0,5,10,15,20 (load 0 kg) (step 0.5 m, height 0.05 m, degree 5, started from rabbit_0.50.yaml)
  rcbf_version: 0.1.0
  git: 36f80cc-dirty
  date: 2026-12-22T13:43:32Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 1344.99
  max_constraint_violation: 2.80284e-06
  feasible: true
  evaluations: 3716
  seconds: 0.714834
  nlopt_status: 3
  settings.step_length: 0.5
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
  constraint.periodicity: -2.80284e-06
  constraint.eigenvalue: -0.406898
  constraint.phase_velocity: -2.52422
  constraint.torque_q31: -0.909771
  constraint.torque_q32: -0.971006
  constraint.torque_q41: -0.964795
  constraint.torque_q42: -0.995639
  constraint.normal_force: -0.423563
  constraint.friction+: -0.0200691
  constraint.friction-: -0.272832
  constraint.torso: -0.137894
  constraint.contact_pull: 2.48166e-06
  constraint.reach: -0.398871
  constraint.clearance: -1.99072e-08
  constraint.corner_current_back: -3.08357
  constraint.corner_target_near: -1.92402
  constraint.clearance_mid: -2.65767
  constraint.swing_descent: -11.7256
  constraint.touchdown_forward: -7.96639e-08
  constraint.impact_friction+: -0.577172
  constraint.impact_friction-: -0.419724
  constraint.liftoff: -0.290133
  constraint.speed_min: -0.339973
