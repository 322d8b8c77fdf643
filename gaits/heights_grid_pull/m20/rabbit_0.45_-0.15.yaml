format: rcbf-gait-1
model:
  file: models/rabbit.yaml
  load_mass: 20
  load_position: 0.23999999999999999
  rotor_inertia: false
  femur_length: 0.40000000000000002
  tibia_length: 0.40000000000000002
phase:
  theta_plus: -0.21472452685376775
  theta_minus: 0.41672653310406649
bezier:
  degree: 5
  coefficients:
    q31: [-0.12400623453757773, -0.19675791257109884, -0.11075740951293954, 0.39702773136430108, 0.01646877935215086, -0.0070773604567340442]
    q32: [-0.0070773604567340442, -0.22003663714404403, -0.850859292238489, -0.76565452460267858, -0.23213533123746022, -0.12400623453757773]
    q41: [0.028938541388660897, -0.052551571591673882, 5.9557004103817993e-23, 0.32202115869499226, 0.84510236720178855, 1.0579829131426419]
    q42: [1.0579829131426419, 1.2294563956046471, 1.6029479648949425, 1.5070065273199738, 0, 0.028938541388660897]
properties:
  dtheta_plus: 0.5513515533727622
  step_length: 0.45000000000000001
  step_height: -0.14999999999999999
  step_duration: 1.4018910433407559
  speed: 0.32099498897406042
  max_abs_torque: 87.614249071542019
  min_normal_force_mg: 1.1799473571311769
  max_friction_ratio: 0.48130162600865056
  swing_clearance_mid: 0.13000568770587395
  cost_of_transport: 0.53662588145547774
  torque_cost: 4725.5630299576469
  zero_dynamics_eigenvalue: 0.43214876754857312
  impact_friction_ratio: 0.1566671526120535
  liftoff_velocity: 0.37155348641712038
provenance:
  command: rcbf gait library --clearance-floor 0.06 --descent-rate 0.1 --speed-min 0.3 --friction 0.5 --torso-max 0.6 --reach-r1 0.5 --touchdown-forward 0 --contact-pull-mass 200 --step-first 0.3 --step-spacing 0.05 --step-count 8 --max-seconds 60 --height-min -0.2 --height-max 0.2 --height-spacing 0.05 --out gaits/heights_grid_pull --loads 0,5,10,15,20 (load 20 kg) (step 0.45 m, height -0.15 m, degree 5, started from rabbit_0.45_-0.10.yaml)
  rcbf_version: 0.1.0
  git: 36f80cc-dirty
  date: 2026-12-22T13:44:08Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 4725.56
  max_constraint_violation: 6.61021e-07
  feasible: true
  evaluations: 1547
  seconds: 0.250349
  nlopt_status: 3
  settings.step_length: 0.45
  settings.step_height: -0.15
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
  constraint.periodicity: 1.19765e-07
  constraint.eigenvalue: -0.467851
  constraint.phase_velocity: -1.11203e-05
  constraint.torque_q31: -0.869379
  constraint.torque_q32: -0.983443
  constraint.torque_q41: -0.659069
  constraint.torque_q42: -0.974812
  constraint.normal_force: -0.980457
  constraint.friction+: -0.0222871
  constraint.friction-: -0.566697
  constraint.torso: -0.712881
  constraint.contact_pull: 5.01589e-07
  constraint.reach: -0.00019503
  constraint.clearance: 6.61021e-07
  constraint.corner_previous_front: -5.99738e-08
  constraint.corner_current_front: -2.68526
  constraint.clearance_mid: -1.60011
  constraint.swing_descent: -7.13442
  constraint.touchdown_forward: -5.33724
  constraint.impact_friction+: -0.648754
  constraint.impact_friction-: -0.339195
  constraint.liftoff: -0.24368
  constraint.speed_min: -0.0699823
