format: rcbf-gait-1
model:
  file: models/rabbit.yaml
  load_mass: 10
  load_position: 0.23999999999999999
  rotor_inertia: false
  femur_length: 0.40000000000000002
  tibia_length: 0.40000000000000002
phase:
  theta_plus: -0.28869418960957188
  theta_minus: 0.12701830857938806
bezier:
  degree: 5
  coefficients:
    q31: [-1.1774438056014593, -2.1383614962391415, -0.8031397382524007, -0.19566728991117538, 0.1909616523159838, -0.47961403045323669]
    q32: [-0.47961403045323669, -1.6669584341401156, 0.57247177766112267, -1.4975985786097323, -1.5, -1.1774438056014593]
    q41: [0.98187730243401516, 1.1522994447858828, 6.9961216724067779e-06, 0.0060273607285061814, 0, 0.41764274851548971]
    q42: [0.41764274851548971, 1.0383307594982194, 1.7999863727608127, 1.1165535583700315, 1.8, 0.98187730243401516]
properties:
  dtheta_plus: 0.2000000487067479
  step_length: 0.29999999999999999
  step_height: 0.10000000000000001
  step_duration: 1.5251836858270613
  speed: 0.19669761930171642
  max_abs_torque: 66.009003851081644
  min_normal_force_mg: 1.0080458264896477
  max_friction_ratio: 0.18444726119598728
  swing_clearance_mid: 0.21475749766402294
  cost_of_transport: 1.0468348923793078
  torque_cost: 10824.848851790872
  zero_dynamics_eigenvalue: 0.54470235887343976
  impact_friction_ratio: 0.31302720239403603
  liftoff_velocity: 0.10839362690542972
provenance:
  command: rcbf gait library --clearance-floor 0.06 --descent-rate 0.1 --friction 0.5 --step-first 0.3 --step-spacing 0.05 --step-count 8 --max-seconds 60 --height-min -0.2 --height-max 0.2 --height-spacing 0.05 --out /tmp/heights_m10f (step 0.3 m, height 0.1 m, degree 5, started from rabbit_0.30_+0.05.yaml)
  rcbf_version: 0.1.0
  git: 1920049-dirty
  date: 2026-12-22T08:05:19Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 10824.2
  max_constraint_violation: 4.3312e-06
  feasible: true
  evaluations: 4789
  seconds: 1.15101
  nlopt_status: 3
  settings.step_length: 0.3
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
  constraint.periodicity: -4.3312e-06
  constraint.eigenvalue: -0.355298
  constraint.phase_velocity: -1.00001e-05
  constraint.torque_q31: -0.874241
  constraint.torque_q32: -0.984385
  constraint.torque_q41: -0.806347
  constraint.torque_q42: -0.996536
  constraint.normal_force: -0.808045
  constraint.friction+: -0.460336
  constraint.friction-: -0.443227
  constraint.clearance: -1.20241e-05
  constraint.corner_current_back: -3.48398
  constraint.corner_target_near: -2.37446
  constraint.clearance_mid: -3.29515
  constraint.swing_descent: -32.9858
  constraint.impact_friction+: -0.178435
  constraint.impact_friction-: -0.775902
  constraint.liftoff: -0.342888
