format: rcbf-gait-1
model:
  file: models/rabbit.yaml
  load_mass: 5
  load_position: 0.23999999999999999
  rotor_inertia: false
  femur_length: 0.40000000000000002
  tibia_length: 0.40000000000000002
phase:
  theta_plus: -0.24846577538193609
  theta_minus: 0.14264077552131357
bezier:
  degree: 5
  coefficients:
    q31: [-0.87554483099546476, -0.79349894704918489, -0.41745476134057852, 0.059319130335122039, -0.25513836509669258, -0.27946458833543686]
    q32: [-0.27946458833543686, -0.47023532048906652, -0.74183190962421641, -1.3734059151248452, -1.4890814465431457, -0.87554483099546476]
    q41: [0.63250109277027278, 0.45751512722651799, 5.0714318947661999e-16, 3.4813054132151744e-17, 0, 0.22255370925671616]
    q42: [0.22255370925671616, 0.5528708707633625, 1.7999999999999983, 1.7999999999999967, 1.8, 0.63250109277027278]
properties:
  dtheta_plus: 0.58927243239139049
  step_length: 0.29999999999999999
  step_height: 0.050000000000000003
  step_duration: 0.95812788868785259
  speed: 0.31311060197908158
  max_abs_torque: 41.060027815795102
  min_normal_force_mg: 0.45654018261346868
  max_friction_ratio: 0.50001930377047421
  swing_clearance_mid: 0.21820120119682757
  cost_of_transport: 0.4649947275661791
  torque_cost: 1544.5566764247992
  zero_dynamics_eigenvalue: 0.54199498758117226
  impact_friction_ratio: 0.070077769814405069
  liftoff_velocity: 0.42797801433194355
provenance:
  command: rcbf gait library --clearance-floor 0.06 --descent-rate 0.1 --speed-min 0.3 --friction 0.5 --torso-max 0.6 --reach-r1 0.5 --step-first 0.3 --step-spacing 0.05 --step-count 8 --max-seconds 60 --height-min -0.2 --height-max 0.2 --height-spacing 0.05 --out gaits/heights_grid --loads 0,5,10,15,20 (load 5 kg) (step 0.3 m, height 0.05 m, degree 5, started from rabbit_0.30.yaml)
  rcbf_version: 0.1.0
  git: 1323ce1-dirty
  date: 2026-12-22T11:14:12Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 1544.56
  max_constraint_violation: 8.48652e-06
  feasible: true
  evaluations: 1617
  seconds: 0.260611
  nlopt_status: 3
  settings.step_length: 0.3
  settings.step_height: 0.05
  settings.stone_width: 0.05
  settings.corner_clearance: 0.02
  settings.speed: free
  settings.reach_R1: 0.5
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
  constraint.periodicity: 8.03466e-07
  constraint.eigenvalue: -0.358005
  constraint.phase_velocity: -1.26885
  constraint.torque_q31: -0.931309
  constraint.torque_q32: -0.92507
  constraint.torque_q41: -0.944781
  constraint.torque_q42: -0.94359
  constraint.normal_force: -0.256541
  constraint.friction+: 8.48652e-06
  constraint.friction-: -0.44168
  constraint.torso: -0.437938
  constraint.reach: -0.4
  constraint.clearance: 7.95716e-07
  constraint.corner_current_back: -3.93867
  constraint.corner_target_near: -0.850837
  constraint.clearance_mid: -3.36402
  constraint.swing_descent: -19.8821
  constraint.impact_friction+: -0.568683
  constraint.impact_friction-: -0.42887
  constraint.liftoff: -0.488815
  constraint.speed_min: -0.0436987
