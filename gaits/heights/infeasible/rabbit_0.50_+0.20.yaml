format: rcbf-gait-1
model:
  file: models/rabbit.yaml
  load_mass: 0
  rotor_inertia: false
  femur_length: 0.40000000000000002
  tibia_length: 0.40000000000000002
phase:
  theta_plus: -0.51018383938599421
  theta_minus: 0.22489746093308957
bezier:
  degree: 5
  coefficients:
    q31: [-1.7101844393719232, -3.6255955058715381, -0.7340620871141561, -0.27036359594611781, 1.1673420127381986, -0.47212161333510588]
    q32: [-0.47212161333510588, -2.4475859059895044, 1.5, -1.3854293387134407, -1.5, -1.7101844393719232]
    q41: [1.2000012, 1.357138754184809, 0, 0, 3.2524053762694738e-11, 0.19403814856453289]
    q42: [0.19403814856453289, 0.41748836150570823, 1.7999999999968774, 1.8, 1.7999999999946326, 1.2000012]
properties:
  dtheta_plus: 0.26208058491852271
  step_length: 0.5
  step_height: 0.20000000000000001
  step_duration: 651772.63084198046
  speed: 7.6713868662156651e-07
  max_abs_torque: 2688.0678791332957
  min_normal_force_mg: -5.0706443684999352
  max_friction_ratio: 69.926422708016176
  swing_clearance_mid: 0.30703759019981519
  cost_of_transport: 8.6754683646091415
  torque_cost: 643065268280.73523
  zero_dynamics_eigenvalue: 0.37466461977003618
  impact_friction_ratio: 0.34421669625842388
  liftoff_velocity: 0.082360879207267507
provenance:
  command: rcbf gait library --clearance-floor 0.06 --descent-rate 0.1 --step-first 0.3 --step-spacing 0.05 --step-count 8 --max-seconds 60 --height-min -0.2 --height-max 0.2 --height-spacing 0.05 --out gaits/heights (step 0.5 m, height 0.2 m, degree 5, started from rabbit_0.50_+0.15.yaml)
  rcbf_version: 0.1.0
  git: 90ac1b8-dirty
  date: 2026-12-22T07:15:54Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 6.42441e+11
  max_constraint_violation: 126321
  feasible: false
  evaluations: 255
  seconds: 0.0655069
  nlopt_status: "stopped: nlopt roundoff-limited"
  settings.step_length: 0.5
  settings.step_height: 0.2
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
  constraint.periodicity: -0.351469
  constraint.eigenvalue: -0.525335
  constraint.phase_velocity: 126321
  constraint.torque_q31: 278.862
  constraint.torque_q32: 80.3406
  constraint.torque_q41: 58.4513
  constraint.torque_q42: 1.12546
  constraint.normal_force: 4.55347
  constraint.friction+: -0.423559
  constraint.friction-: 11.7805
  constraint.clearance: 0.0698102
  constraint.corner_current_back: -4.72534
  constraint.corner_target_near: -3.63858
  constraint.clearance_mid: -5.14075
  constraint.swing_descent: -35.1817
  constraint.impact_friction+: -0.241856
  constraint.impact_friction-: -0.892805
  constraint.liftoff: -0.277873
