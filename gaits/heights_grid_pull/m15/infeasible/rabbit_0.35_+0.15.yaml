format: rcbf-gait-1
model:
  file: models/rabbit.yaml
  load_mass: 15
  load_position: 0.23999999999999999
  rotor_inertia: false
  femur_length: 0.40000000000000002
  tibia_length: 0.40000000000000002
phase:
  theta_plus: -0.36101119845792773
  theta_minus: 0.15095771364207033
bezier:
  degree: 5
  coefficients:
    q31: [-1.2327788319749189, -1.9830355384852165, -0.94604973223304989, -0.1949821712964481, 0.16809770255597245, -0.36359000454325646]
    q32: [-0.36359000454325646, -1.2401073926299462, 1.5, -1.5, -1.4999999999995481, -1.2327788319749189]
    q41: [1.2000012, 1.6088577957604242, 1.720147461969912e-13, 0.86084158767331243, 0, 0.48556136933667121]
    q42: [0.48556136933667121, 1.2065448517024024, 1.8, 1.8, 1.8, 1.2000012]
properties:
  dtheta_plus: 0.14414057256719678
  step_length: 0.34999999999999976
  step_height: 0.14999999999999999
  step_duration: 481251.12203381839
  speed: 7.2727103164115763e-07
  max_abs_torque: 93.482011656428753
  min_normal_force_mg: 1.0588123504524036
  max_friction_ratio: 0.30958276734540124
  swing_clearance_mid: 0.32849841851558143
  cost_of_transport: 1.1938744257748799
  torque_cost: 5137719221.8569527
  zero_dynamics_eigenvalue: 0.43053378227620459
  impact_friction_ratio: 0.26485254875581782
  liftoff_velocity: 0.030222791939229721
provenance:
  command: rcbf gait library --clearance-floor 0.06 --descent-rate 0.1 --speed-min 0.3 --friction 0.5 --torso-max 0.6 --reach-r1 0.5 --touchdown-forward 0 --contact-pull-mass 200 --step-first 0.3 --step-spacing 0.05 --step-count 8 --max-seconds 60 --height-min -0.2 --height-max 0.2 --height-spacing 0.05 --out gaits/heights_grid_pull --loads 0,5,10,15,20 (load 15 kg) (step 0.35 m, height 0.15 m, degree 5, started from rabbit_0.35_+0.10.yaml)
  rcbf_version: 0.1.0
  git: 36f80cc-dirty
  date: 2026-12-22T13:42:41Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 27513.9
  max_constraint_violation: 0.490058
  feasible: false
  evaluations: 1205
  seconds: 0.377458
  nlopt_status: 3
  settings.step_length: 0.35
  settings.step_height: 0.15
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
  constraint.periodicity: -0.490058
  constraint.eigenvalue: -0.469466
  constraint.phase_velocity: 0.0383418
  constraint.torque_q31: 0.291506
  constraint.torque_q32: -0.557255
  constraint.torque_q41: 5.64938e-05
  constraint.torque_q42: -0.969322
  constraint.normal_force: -0.546363
  constraint.friction+: -0.14692
  constraint.friction-: -0.0596426
  constraint.torso: 0.0209017
  constraint.contact_pull: 0.0702903
  constraint.reach: 1.23835e-06
  constraint.clearance: 0.0700079
  constraint.corner_current_back: -4.65665
  constraint.corner_target_near: -2.12377
  constraint.clearance_mid: -5.56997
  constraint.swing_descent: -25.2235
  constraint.touchdown_forward: -9.96243
  constraint.impact_friction+: -0.22731
  constraint.impact_friction-: -0.73936
  constraint.liftoff: -0.136421
  constraint.speed_min: 0.166938
