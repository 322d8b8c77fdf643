format: rcbf-gait-1
model:
  file: models/rabbit.yaml
  load_mass: 10
  load_position: 0.23999999999999999
  rotor_inertia: false
  femur_length: 0.40000000000000002
  tibia_length: 0.40000000000000002
phase:
  theta_plus: -0.13409912798248008
  theta_minus: 0.69529859161732399
bezier:
  degree: 5
  coefficients:
    q31: [-0.071665926676808905, 0.15525134003244809, 0.1404550633129546, 0.45530574099797649, 0.45505344229854805, 0.5461195569757894]
    q32: [0.5461195569757894, 0.46942757412005753, -0.24632246394425325, -0.41151090539301088, -0.40028673525629305, -0.071665926676808905]
    q41: [0.12647772802001675, -0.038712226144951206, 0, 0.033334927777883813, 0.36218709869369725, 0.54970219991442826]
    q42: [0.54970219991442826, 0.87259059139916062, 1.8, 1.8, 1.293513262952283, 0.12647772802001675]
properties:
  dtheta_plus: 1.2567491752387103
  step_length: 0.6000000000000002
  step_height: -0.20000000000000001
  step_duration: 0.57309787636596821
  speed: 1.0469415866703593
  max_abs_torque: 39.857561167080561
  min_normal_force_mg: 0.19667411769616153
  max_friction_ratio: 0.36582032547542115
  swing_clearance_mid: 0.25227111758654797
  cost_of_transport: 0.21893313002210432
  torque_cost: 167.82927500821256
  zero_dynamics_eigenvalue: 0.29728430812462231
  impact_friction_ratio: 0.24152294621630216
  liftoff_velocity: 0.76671003112343528
provenance:
  command: rcbf gait library --clearance-floor 0.06 --descent-rate 0.1 --friction 0.5 --step-first 0.3 --step-spacing 0.05 --step-count 8 --max-seconds 60 --height-min -0.2 --height-max 0.2 --height-spacing 0.05 --out /tmp/heights_m10f (step 0.6 m, height -0.2 m, degree 5, started from rabbit_0.60_-0.15.yaml)
  rcbf_version: 0.1.0
  git: 1920049-dirty
  date: 2026-12-22T08:05:42Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 167.829
  max_constraint_violation: 8.76548e-06
  feasible: true
  evaluations: 562
  seconds: 0.162699
  nlopt_status: 3
  settings.step_length: 0.6
  settings.step_height: -0.2
  settings.stone_width: 0.05
  settings.corner_clearance: 0.02
  settings.speed: free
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
  constraint.periodicity: -8.76548e-06
  constraint.eigenvalue: -0.602716
  constraint.phase_velocity: -25.2559
  constraint.torque_q31: -0.995745
  constraint.torque_q32: -0.992467
  constraint.torque_q41: -0.988238
  constraint.torque_q42: -0.929394
  constraint.normal_force: 6.25056e-06
  constraint.friction+: -0.0407355
  constraint.friction-: -0.127962
  constraint.clearance: -3.46215e-07
  constraint.corner_previous_front: -0.0317229
  constraint.corner_current_front: -3.82159
  constraint.clearance_mid: -4.04542
  constraint.swing_descent: -4.87521
  constraint.impact_friction+: -0.720798
  constraint.impact_friction-: -0.251253
  constraint.liftoff: -0.268038
