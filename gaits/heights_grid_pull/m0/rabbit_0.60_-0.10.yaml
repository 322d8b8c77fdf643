format: rcbf-gait-1
model:
  file: models/rabbit.yaml
  load_mass: 0
  rotor_inertia: false
  femur_length: 0.40000000000000002
  tibia_length: 0.40000000000000002
phase:
  theta_plus: -0.22475868847676084
  theta_minus: 0.55523797440458156
bezier:
  degree: 5
  coefficients:
    q31: [0.16301172007391265, 0.23846554336403691, -0.039449785571100654, 0.64386968003742151, 0.96421826826468959, 0.95523797440457892]
    q32: [0.95523797440457892, 0.79173757505117603, 1.1418497468140991, -0.81984321271766891, 0.085425580385411481, 0.16301172007391265]
    q41: [0.024459182898653044, -0.26592873843022258, 4.8073833495033014e-15, 5.3089145221878881e-16, 2.9180610505320629e-14, 5.3264934381764609e-15]
    q42: [5.3264934381764609e-15, 0.11021744349268314, 0.71296600675194777, 1.8, 0.23700680974868354, 0.024459182898653044]
properties:
  dtheta_plus: 0.97972573772946214
  step_length: 0.60000000000000009
  step_height: -0.10000000000000001
  step_duration: 1.2209148914652375
  speed: 0.49143474634823359
  max_abs_torque: 105.06879441357005
  min_normal_force_mg: 0.80449274454946207
  max_friction_ratio: 0.42200013311927054
  swing_clearance_mid: 0.1366248721795737
  cost_of_transport: 0.3310173485476775
  torque_cost: 3876.3158813190171
  zero_dynamics_eigenvalue: 0.58873457703027376
  impact_friction_ratio: 0.19952183725509651
  liftoff_velocity: 0.49416306723005843
provenance:
  command: rcbf gait library --clearance-floor 0.06 --descent-rate 0.1 --speed-min 0.3 --friction 0.5 --torso-max 0.6 --reach-r1 0.5 --touchdown-forward 0 --contact-pull-mass 200 --step-first 0.3 --step-spacing 0.05 --step-count 8 --max-seconds 60 --height-min -0.2 --height-max 0.2 --height-spacing 0.05 --out gaits/heights_grid_pull --loads 0,5,10,15,20 (load 0 kg) (step 0.6 m, height -0.1 m, degree 5, started from rabbit_0.60_-0.05.yaml)
  rcbf_version: 0.1.0
  git: 36f80cc-dirty
  date: 2026-12-22T13:43:42Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 3876.32
  max_constraint_violation: 1.8336e-06
  feasible: true
  evaluations: 341
  seconds: 0.0881313
  nlopt_status: 3
  settings.step_length: 0.6
  settings.step_height: -0.1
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
  constraint.periodicity: 7.24735e-07
  constraint.eigenvalue: -0.311265
  constraint.phase_velocity: -1.34979
  constraint.torque_q31: -0.509359
  constraint.torque_q32: -0.831651
  constraint.torque_q41: -0.864825
  constraint.torque_q42: -0.978052
  constraint.normal_force: -0.604756
  constraint.friction+: -0.190386
  constraint.friction-: -0.0692261
  constraint.torso: -0.246383
  constraint.contact_pull: 1.8336e-06
  constraint.reach: -0.4
  constraint.clearance: -1.36626e-06
  constraint.corner_previous_front: -2.56419
  constraint.corner_current_front: -0.986034
  constraint.clearance_mid: -1.7325
  constraint.swing_descent: -4.83975
  constraint.touchdown_forward: 4.96177e-09
  constraint.impact_friction+: -0.686001
  constraint.impact_friction-: -0.29467
  constraint.liftoff: -0.336516
  constraint.speed_min: -0.638103
