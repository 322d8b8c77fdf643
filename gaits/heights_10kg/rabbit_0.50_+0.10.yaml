format: rcbf-gait-1
model:
  file: models/rabbit.yaml
  load_mass: 10
  load_position: 0.23999999999999999
  rotor_inertia: false
  femur_length: 0.40000000000000002
  tibia_length: 0.40000000000000002
phase:
  theta_plus: -0.38683647965515711
  theta_minus: 0.28989202864028146
bezier:
  degree: 5
  coefficients:
    q31: [-1.2873994336555539, -1.9930154788233296, -1.3355327874655591, 0.71409058047007834, 0.17693598740508798, -0.18750513625986898]
    q32: [-0.18750513625986898, -0.84701494530310972, 0.4997560558191122, -0.57697808448337162, -1.5, -1.2873994336555539]
    q41: [0.90520364757649641, 1.1311850201019524, 0, 3.8050308177439273e-22, 3.5255404265586472e-21, 0.058872069376003776]
    q42: [0.058872069376003776, 0.17934085873847153, 1.8, 1.5960122219141668, 1.8, 0.90520364757649641]
properties:
  dtheta_plus: 0.54454060918633274
  step_length: 0.50000000000000011
  step_height: 0.10000000000000001
  step_duration: 1.5561647227564048
  speed: 0.32130274686754218
  max_abs_torque: 89.52924965416652
  min_normal_force_mg: 0.91197927791052202
  max_friction_ratio: 0.37930812813214559
  swing_clearance_mid: 0.30251405878299514
  cost_of_transport: 0.58792689098473427
  torque_cost: 5805.1284558333709
  zero_dynamics_eigenvalue: 0.48236610171176447
  impact_friction_ratio: 0.011087638840606324
  liftoff_velocity: 0.12433501387714418
provenance:
  command: rcbf gait library --clearance-floor 0.06 --descent-rate 0.1 --friction 0.5 --step-first 0.3 --step-spacing 0.05 --step-count 8 --max-seconds 60 --height-min -0.2 --height-max 0.2 --height-spacing 0.05 --out /tmp/heights_m10f (step 0.5 m, height 0.1 m, degree 5, started from rabbit_0.50_+0.05.yaml)
  rcbf_version: 0.1.0
  git: 1920049-dirty
  date: 2026-12-22T08:05:34Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 5805.13
  max_constraint_violation: 1.85854e-06
  feasible: true
  evaluations: 6489
  seconds: 1.57402
  nlopt_status: 3
  settings.step_length: 0.5
  settings.step_height: 0.1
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
  constraint.periodicity: -1.85854e-06
  constraint.eigenvalue: -0.417634
  constraint.phase_velocity: -1.03717
  constraint.torque_q31: -0.821299
  constraint.torque_q32: -0.832682
  constraint.torque_q41: -0.643755
  constraint.torque_q42: -0.976323
  constraint.normal_force: -0.711979
  constraint.friction+: -0.34548
  constraint.friction-: -0.193248
  constraint.clearance: -1.29979e-12
  constraint.corner_current_back: -4.15756
  constraint.corner_target_near: -1.11129
  constraint.clearance_mid: -5.05028
  constraint.swing_descent: -16.7686
  constraint.impact_friction+: -0.488882
  constraint.impact_friction-: -0.511056
  constraint.liftoff: -0.170636
