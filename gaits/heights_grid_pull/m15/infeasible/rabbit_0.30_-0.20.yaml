format: rcbf-gait-1
model:
  file: models/rabbit.yaml
  load_mass: 15
  load_position: 0.23999999999999999
  rotor_inertia: false
  femur_length: 0.40000000000000002
  tibia_length: 0.40000000000000002
phase:
  theta_plus: -0.019248495098953794
  theta_minus: 0.44577779932382122
bezier:
  degree: 5
  coefficients:
    q31: [0.27936182420037592, 0.60518544078484737, 0.034619466639175318, 0.54892302453394104, 0.35832513132379645, 0.24577779932382138]
    q32: [0.24577779932382138, 0.32019451020613388, 1.4999999998290046, -0.26615934395851187, -0.12375383088889985, 0.27936182420037592]
    q41: [0.20277936140134062, -0.24719665239714184, 0.55321087112582634, 0.63194754105642814, 0.97153631170210808, 1.2]
    q42: [1.2, 1.2239694619315988, 0.3649789652240959, 1.8, 1.1085810202645932, 0.20277936140134062]
properties:
  dtheta_plus: 0.97400260753199353
  step_length: 0.29999999999999999
  step_height: -0.20000000000000001
  step_duration: 0.4140378698318784
  speed: 0.72457140242223761
  max_abs_torque: 270.30574911235345
  min_normal_force_mg: 0.14819114982678519
  max_friction_ratio: 4.3358851350755678
  swing_clearance_mid: 0.18000070978490348
  cost_of_transport: 2.8777437347040364
  torque_cost: 52196.277176604483
  zero_dynamics_eigenvalue: 0.4938819973900283
  impact_friction_ratio: 0.05986114473183303
  liftoff_velocity: 0.49107490493586742
provenance:
  command: rcbf gait library --clearance-floor 0.06 --descent-rate 0.1 --speed-min 0.3 --friction 0.5 --torso-max 0.6 --reach-r1 0.5 --touchdown-forward 0 --contact-pull-mass 200 --step-first 0.3 --step-spacing 0.05 --step-count 8 --max-seconds 60 --height-min -0.2 --height-max 0.2 --height-spacing 0.05 --out gaits/heights_grid_pull --loads 0,5,10,15,20 (load 15 kg) (step 0.3 m, height -0.2 m, degree 5, started from rabbit_0.35_-0.20.yaml)
  rcbf_version: 0.1.0
  git: 36f80cc-dirty
  date: 2026-12-22T13:43:10Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 29972.6
  max_constraint_violation: 0.968474
  feasible: false
  evaluations: 1107
  seconds: 0.313475
  nlopt_status: 3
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
  constraint.periodicity: 0.457821
  constraint.eigenvalue: -0.406118
  constraint.phase_velocity: -6.1237
  constraint.torque_q31: 0.751867
  constraint.torque_q32: -0.162338
  constraint.torque_q41: -0.0215872
  constraint.torque_q42: -0.954236
  constraint.normal_force: -0.559443
  constraint.friction+: -0.0735858
  constraint.friction-: 0.00803478
  constraint.torso: -0.219797
  constraint.contact_pull: 0.968474
  constraint.reach: -0.4
  constraint.clearance: 0.00294816
  constraint.corner_previous_front: 0.0208975
  constraint.corner_current_front: -0.740847
  constraint.clearance_mid: -2.60001
  constraint.swing_descent: -10.8635
  constraint.touchdown_forward: 0.0874791
  constraint.impact_friction+: -0.439352
  constraint.impact_friction-: -0.558861
  constraint.liftoff: -0.299417
  constraint.speed_min: -0.748702
