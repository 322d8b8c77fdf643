format: rcbf-gait-1
model:
  file: models/rabbit.yaml
  load_mass: 5
  load_position: 0.23999999999999999
  rotor_inertia: false
  femur_length: 0.40000000000000002
  tibia_length: 0.40000000000000002
phase:
  theta_plus: -0.0015412411859737074
  theta_minus: 0.46958869567814282
bezier:
  degree: 5
  coefficients:
    q31: [0.2309165630816927, 0.21075036387449797, 0.67567448043958001, 0.37977021880690925, 0.41203450632172323, 0.2695880956781429]
    q32: [0.2695880956781429, 0.17108250139100495, 1.4999999999999998, -0.40264824840027885, -0.054583007056376719, 0.2309165630816927]
    q41: [0.33508439146466712, 0.22290221173756333, 0.51416224181389636, 0.91961209736220861, 1.0150569684091491, 1.2000012]
    q42: [1.2000012, 1.2352314901855317, 1.2236820009139526, 1.8, 1.1030906745634623, 0.33508439146466712]
properties:
  dtheta_plus: 1.0602922549487572
  step_length: 0.30000000000000004
  step_height: -0.20000000000000001
  step_duration: 0.25174390639891575
  speed: 1.191687236014433
  max_abs_torque: 356.44498021497532
  min_normal_force_mg: -1.0187965927469824
  max_friction_ratio: 70.368437509575131
  swing_clearance_mid: 0.18683120287802735
  cost_of_transport: 4.0090400520077942
  torque_cost: 82737.65233314017
  zero_dynamics_eigenvalue: 0.61535168017625719
  impact_friction_ratio: 0.12493061346195361
  liftoff_velocity: 0.46655916365216327
provenance:
  command: rcbf gait library --clearance-floor 0.06 --descent-rate 0.1 --speed-min 0.3 --friction 0.5 --torso-max 0.6 --reach-r1 0.5 --touchdown-forward 0 --contact-pull-mass 200 --step-first 0.3 --step-spacing 0.05 --step-count 8 --max-seconds 60 --height-min -0.2 --height-max 0.2 --height-spacing 0.05 --out gaits/heights_grid_pull --loads 0,5,10,15,20 (load 5 kg) (step 0.3 m, height -0.2 m, degree 5, started from rabbit_0.30_-0.15.yaml)
  rcbf_version: 0.1.0
  git: 36f80cc-dirty
  date: 2026-12-22T13:41:46Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 17365.4
  max_constraint_violation: 1.74379
  feasible: false
  evaluations: 501
  seconds: 0.166414
  nlopt_status: "stopped: nlopt roundoff-limited"
  settings.step_length: 0.3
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
  constraint.periodicity: 1.74379
  constraint.eigenvalue: -0.284648
  constraint.phase_velocity: -4.07919
  constraint.torque_q31: -1.13545e-06
  constraint.torque_q32: -0.475361
  constraint.torque_q41: -0.442024
  constraint.torque_q42: -0.964437
  constraint.normal_force: -0.57559
  constraint.friction+: -0.154472
  constraint.friction-: -0.0128542
  constraint.torso: -0.067394
  constraint.contact_pull: 0.16058
  constraint.reach: -0.4
  constraint.clearance: 0.00188006
  constraint.corner_previous_front: -1.05657
  constraint.corner_current_front: -1.45502
  constraint.clearance_mid: -2.73662
  constraint.swing_descent: -11.3838
  constraint.touchdown_forward: 0.0648788
  constraint.impact_friction+: -0.372176
  constraint.impact_friction-: -0.62011
  constraint.liftoff: -0.235445
  constraint.speed_min: -0.908095
