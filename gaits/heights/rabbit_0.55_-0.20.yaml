format: rcbf-gait-1
model:
  file: models/rabbit.yaml
  load_mass: 0
  rotor_inertia: false
  femur_length: 0.40000000000000002
  tibia_length: 0.40000000000000002
phase:
  theta_plus: -0.11083638195298563
  theta_minus: 0.66185328749866679
bezier:
  degree: 5
  coefficients:
    q31: [0.008294148315415778, 0.22999574329794889, 0.28380497331865195, 0.49665924512626208, 0.45925565808768581, 0.50774991035922645]
    q32: [0.50774991035922645, 0.46773470058772632, -0.10635623423722047, -0.27256937471733778, -0.25375930363881399, 0.008294148315415778]
    q41: [0.15447488726211059, -0.0085153529627312874, 0, 0.17698285599837429, 0.49751367962607645, 0.70094270207779408]
    q42: [0.70094270207779408, 0.95843204429511331, 1.8, 1.8, 1.1847766964527777, 0.15447488726211059]
properties:
  dtheta_plus: 1.20303676110105
  step_length: 0.55000000000000027
  step_height: -0.20000000000000001
  step_duration: 0.5596738197917267
  speed: 0.98271525404685467
  max_abs_torque: 32.820159187359906
  min_normal_force_mg: 0.19887096702617735
  max_friction_ratio: 0.34236952643436114
  swing_clearance_mid: 0.25138313635947618
  cost_of_transport: 0.20943379899590867
  torque_cost: 164.02676022722486
  zero_dynamics_eigenvalue: 0.28599914541575933
  impact_friction_ratio: 0.24800096304169922
  liftoff_velocity: 0.73270443414390163
provenance:
  command: rcbf gait library --clearance-floor 0.06 --descent-rate 0.1 --step-first 0.3 --step-spacing 0.05 --step-count 8 --max-seconds 60 --height-min -0.2 --height-max 0.2 --height-spacing 0.05 --out gaits/heights (step 0.55 m, height -0.2 m, degree 5, started from rabbit_0.55_-0.15.yaml)
  rcbf_version: 0.1.0
  git: 90ac1b8-dirty
  date: 2026-12-22T07:15:56Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 164.027
  max_constraint_violation: 5.08768e-06
  feasible: true
  evaluations: 563
  seconds: 0.0902072
  nlopt_status: 3
  settings.step_length: 0.55
  settings.step_height: -0.2
  settings.stone_width: 0.05
  settings.corner_clearance: 0.02
  settings.speed: free
  settings.degree: 5
  settings.torque_limit: 150
  settings.min_normal_fraction: 0.2
  settings.friction: 0.6
  settings.clearance_mid: 0.05
  settings.clearance_floor: 0.06
  settings.max_eigenvalue: 0.9
  settings.samples: 26
  settings.steps: 100
  settings.final_steps: 400
  settings.final_samples: 201
  constraint.periodicity: -5.08768e-06
  constraint.eigenvalue: -0.614001
  constraint.phase_velocity: -23.4793
  constraint.torque_q31: -0.995801
  constraint.torque_q32: -0.993462
  constraint.torque_q41: -0.994322
  constraint.torque_q42: -0.952126
  constraint.normal_force: 2.89752e-06
  constraint.friction+: -0.057695
  constraint.friction-: -0.140836
  constraint.clearance: -5.8439e-08
  constraint.corner_previous_front: -0.0432743
  constraint.corner_current_front: -3.61908
  constraint.clearance_mid: -4.02766
  constraint.swing_descent: -5.66879
  constraint.impact_friction+: -0.823067
  constraint.impact_friction-: -0.341649
  constraint.liftoff: -0.264145
