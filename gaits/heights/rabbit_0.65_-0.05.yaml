format: rcbf-gait-1
model:
  file: models/rabbit.yaml
  load_mass: 0
  rotor_inertia: false
  femur_length: 0.40000000000000002
  tibia_length: 0.40000000000000002
phase:
  theta_plus: -0.33746707807711063
  theta_minus: 0.5045927292487784
bezier:
  degree: 5
  coefficients:
    q31: [-0.80653853749344284, -0.92079207192830181, -0.28346202223570705, 0.030608969241430167, -0.027079740041509062, 0.13606890392379511]
    q32: [0.13606890392379511, -0.054291983720799408, 0.36460473486455741, -0.81347954641172959, -1.0887143006360891, -0.80653853749344284]
    q41: [0.22127966422362483, 0.36634513634822907, 3.4212507772548445e-17, 0, 8.4706682857219051e-17, 0.02018439604092687]
    q42: [0.02018439604092687, 0.24056360872304136, 0.28114212957008394, 1.8, 1.1631047426424486, 0.22127966422362483]
properties:
  dtheta_plus: 1.0314157418558327
  step_length: 0.65000000000000013
  step_height: -0.050000000000000003
  step_duration: 0.9637294867952837
  speed: 0.67446312363178085
  max_abs_torque: 27.701549252076052
  min_normal_force_mg: 0.39604258238984663
  max_friction_ratio: 0.6000000003032222
  swing_clearance_mid: 0.12913765763002749
  cost_of_transport: 0.12470732846627801
  torque_cost: 324.72076464799653
  zero_dynamics_eigenvalue: 0.41130131323846358
  impact_friction_ratio: 0.49632123870038874
  liftoff_velocity: 0.54709292642529883
provenance:
  command: rcbf gait library --clearance-floor 0.06 --descent-rate 0.1 --step-first 0.3 --step-spacing 0.05 --step-count 8 --max-seconds 60 --height-min -0.2 --height-max 0.2 --height-spacing 0.05 --out gaits/heights (step 0.65 m, height -0.05 m, degree 5, started from rabbit_0.65.yaml)
  rcbf_version: 0.1.0
  git: 90ac1b8-dirty
  date: 2026-12-22T07:16:00Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 324.72
  max_constraint_violation: 2.3391e-06
  feasible: true
  evaluations: 613
  seconds: 0.0982387
  nlopt_status: 3
  settings.step_length: 0.65
  settings.step_height: -0.05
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
  constraint.periodicity: -2.3391e-06
  constraint.eigenvalue: -0.488699
  constraint.phase_velocity: -7.20908
  constraint.torque_q31: -0.965955
  constraint.torque_q32: -0.98224
  constraint.torque_q41: -0.997943
  constraint.torque_q42: -0.997132
  constraint.normal_force: -0.196042
  constraint.friction+: 1.33645e-08
  constraint.friction-: -0.377186
  constraint.clearance: -1.96802e-10
  constraint.corner_previous_front: -0.507111
  constraint.corner_current_front: -1.69833
  constraint.clearance_mid: -1.58275
  constraint.swing_descent: -2.17646
  constraint.impact_friction+: -0.98202
  constraint.impact_friction-: -0.0928694
  constraint.liftoff: -0.270868
