format: rcbf-gait-1
model:
  file: models/rabbit.yaml
  load_mass: 5
  load_position: 0.23999999999999999
  rotor_inertia: false
  femur_length: 0.40000000000000002
  tibia_length: 0.40000000000000002
phase:
  theta_plus: -0.19191106390730628
  theta_minus: 0.52736512022259474
bezier:
  degree: 5
  coefficients:
    q31: [-0.20883116301309662, 0.018637874844363383, 0.14612055649101377, 0.18019750019743505, 0.355409893163177, 0.43112361152095446]
    q32: [0.43112361152095446, 0.31578639652197688, -0.12786346527390172, -0.78237975715066022, -0.54867175334492435, -0.20883116301309662]
    q41: [0.14948750939391983, -0.023658237501360702, 0, 1.2462819269426148e-17, 0.08114177923204717, 0.30813032858561978]
    q42: [0.30813032858561978, 0.74190871171186801, 1.8, 1.8, 1.1427953137240481, 0.14948750939391983]
properties:
  dtheta_plus: 1.2085646211239707
  step_length: 0.54999999999999993
  step_height: -0.10000000000000001
  step_duration: 0.62678897807626521
  speed: 0.8774883082469872
  max_abs_torque: 20.433554518886371
  min_normal_force_mg: 0.20000009266365407
  max_friction_ratio: 0.50004615060467361
  swing_clearance_mid: 0.23132028740272328
  cost_of_transport: 0.1391387305489582
  torque_cost: 79.575594879955631
  zero_dynamics_eigenvalue: 0.38529686723598305
  impact_friction_ratio: 0.32139330327347559
  liftoff_velocity: 0.76916428309511975
provenance:
  command: rcbf gait library --clearance-floor 0.06 --descent-rate 0.1 --speed-min 0.3 --friction 0.5 --torso-max 0.6 --step-first 0.3 --step-spacing 0.05 --step-count 8 --max-seconds 60 --height-min -0.2 --height-max 0.2 --height-spacing 0.05 --out gaits/heights_grid/m5 (step 0.55 m, height -0.1 m, degree 5, started from rabbit_0.55_-0.05.yaml)
  rcbf_version: 0.1.0
  git: 5f7d850-dirty
  date: 2026-12-22T10:32:33Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 79.5756
  max_constraint_violation: 9.25382e-06
  feasible: true
  evaluations: 512
  seconds: 0.125536
  nlopt_status: 3
  settings.step_length: 0.55
  settings.step_height: -0.1
  settings.stone_width: 0.05
  settings.corner_clearance: 0.02
  settings.speed: free
  settings.speed_min: 0.3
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
  constraint.periodicity: 6.99496e-07
  constraint.eigenvalue: -0.514703
  constraint.phase_velocity: -16.797
  constraint.torque_q31: -0.996779
  constraint.torque_q32: -0.997305
  constraint.torque_q41: -0.999243
  constraint.torque_q42: -0.981443
  constraint.normal_force: -3.45471e-07
  constraint.friction+: 9.25382e-06
  constraint.friction-: -0.20001
  constraint.torso: -0.903627
  constraint.clearance: 8.04339e-07
  constraint.corner_previous_front: -0.289149
  constraint.corner_current_front: -3.38621
  constraint.clearance_mid: -3.62641
  constraint.swing_descent: -3.70155
  constraint.impact_friction+: -0.781998
  constraint.impact_friction-: -0.17004
  constraint.liftoff: -0.340826
  constraint.speed_min: -1.92496
