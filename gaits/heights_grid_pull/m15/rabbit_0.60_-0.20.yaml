format: rcbf-gait-1
model:
  file: models/rabbit.yaml
  load_mass: 15
  load_position: 0.23999999999999999
  rotor_inertia: false
  femur_length: 0.40000000000000002
  tibia_length: 0.40000000000000002
phase:
  theta_plus: -0.26785339457573282
  theta_minus: 0.59679257743045611
bezier:
  degree: 5
  coefficients:
    q31: [-0.098646916431628318, -0.66540078642188627, 0.40391755380226024, 0.43060469149016906, 0.33202793601317238, 0.24288506848994534]
    q32: [0.24288506848994534, -0.48968082657991202, -0.46777429680518501, -0.41437721499714569, -0.046208036826209595, -0.098646916431628318]
    q41: [0.010594729814013552, -0.089481959333237507, 0, 0.52674959059285786, 0.86755242360194118, 1.0568227039832441]
    q42: [1.0568227039832441, 1.2223101253775659, 1.7223617113619281, 0.61426060439080776, 2.7076981870099092e-21, 0.010594729814013552]
properties:
  dtheta_plus: 0.50447346485070566
  step_length: 0.60000000000000009
  step_height: -0.20000000000000001
  step_duration: 1.6516024360176811
  speed: 0.36328355233400544
  max_abs_torque: 90.203871332327438
  min_normal_force_mg: 1.0755284820908437
  max_friction_ratio: 0.48332486477730335
  swing_clearance_mid: 0.071185035464755131
  cost_of_transport: 0.40524486271377136
  torque_cost: 4701.3570853596439
  zero_dynamics_eigenvalue: 0.41551120472350317
  impact_friction_ratio: 0.24661897006992053
  liftoff_velocity: 0.34639593370651078
provenance:
  command: rcbf gait library --clearance-floor 0.06 --descent-rate 0.1 --speed-min 0.3 --friction 0.5 --torso-max 0.6 --reach-r1 0.5 --touchdown-forward 0 --contact-pull-mass 200 --step-first 0.3 --step-spacing 0.05 --step-count 8 --max-seconds 60 --height-min -0.2 --height-max 0.2 --height-spacing 0.05 --out gaits/heights_grid_pull --loads 0,5,10,15,20 (load 15 kg) (step 0.6 m, height -0.2 m, degree 5, started from rabbit_0.60_-0.15.yaml)
  rcbf_version: 0.1.0
  git: 36f80cc-dirty
  date: 2026-12-22T13:43:05Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 4701.34
  max_constraint_violation: 6.19097e-06
  feasible: true
  evaluations: 2431
  seconds: 0.544062
  nlopt_status: 3
  settings.step_length: 0.6
  settings.step_height: -0.2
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
  constraint.periodicity: -4.64061e-06
  constraint.eigenvalue: -0.484489
  constraint.phase_velocity: -0.000478857
  constraint.torque_q31: -0.827456
  constraint.torque_q32: -0.966764
  constraint.torque_q41: -0.639438
  constraint.torque_q42: -0.996715
  constraint.normal_force: -0.875529
  constraint.friction+: -0.0179344
  constraint.friction-: -0.437166
  constraint.torso: -0.473605
  constraint.contact_pull: 6.19097e-06
  constraint.reach: -0.30052
  constraint.clearance: 2.94675e-10
  constraint.corner_previous_front: 1.2892e-08
  constraint.corner_current_front: -1.90313
  constraint.clearance_mid: -0.423701
  constraint.swing_descent: -6.18
  constraint.touchdown_forward: -0.892711
  constraint.impact_friction+: -0.7249
  constraint.impact_friction-: -0.24601
  constraint.liftoff: -0.187481
  constraint.speed_min: -0.211052
