format: rcbf-gait-1
model:
  file: models/rabbit.yaml
  load_mass: 15
  load_position: 0.23999999999999999
  rotor_inertia: false
  femur_length: 0.40000000000000002
  tibia_length: 0.40000000000000002
phase:
  theta_plus: -0.26193032090283902
  theta_minus: 0.44295238478322857
bezier:
  degree: 5
  coefficients:
    q31: [-0.13721588730630524, 0.0001062197750022198, 0.022670326576126915, 0.096997243261379082, 0.38470481558207548, 0.55679050899573879]
    q32: [0.55679050899573879, 0.60591859528773817, -0.23817249132293095, -1.3261931480039546, -0.31094319639971946, -0.13721588730630524]
    q41: [0.0092578077895824444, 0.019132113044855292, 8.2635708477005968e-16, 6.9987314876748244e-17, 8.8388987071235303e-15, 0.031010426557629554]
    q42: [0.031010426557629554, 0.1615746225427066, 1.2204506527107537, 1.7999999999996614, 0, 0.0092578077895824444]
properties:
  dtheta_plus: 1.0638386936412429
  step_length: 0.54999999999999993
  step_height: -0.050000000000000003
  step_duration: 1.2367250539400916
  speed: 0.44472293841525312
  max_abs_torque: 41.87085170944745
  min_normal_force_mg: 1.0882703244450389
  max_friction_ratio: 0.41321379851624901
  swing_clearance_mid: 0.089449335071168756
  cost_of_transport: 0.21451695693476203
  torque_cost: 769.94934971853354
  zero_dynamics_eigenvalue: 0.54280216432610284
  impact_friction_ratio: 0.24856079667051154
  liftoff_velocity: 0.51844799668146546
provenance:
  command: rcbf gait library --clearance-floor 0.06 --descent-rate 0.1 --speed-min 0.3 --friction 0.5 --torso-max 0.6 --reach-r1 0.5 --touchdown-forward 0 --contact-pull-mass 200 --step-first 0.3 --step-spacing 0.05 --step-count 8 --max-seconds 60 --height-min -0.2 --height-max 0.2 --height-spacing 0.05 --out gaits/heights_grid_pull --loads 0,5,10,15,20 (load 15 kg) (step 0.55 m, height -0.05 m, degree 5, started from rabbit_0.55.yaml)
  rcbf_version: 0.1.0
  git: 36f80cc-dirty
  date: 2026-12-22T13:42:58Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 769.95
  max_constraint_violation: 3.37621e-06
  feasible: true
  evaluations: 835
  seconds: 0.212774
  nlopt_status: 3
  settings.step_length: 0.55
  settings.step_height: -0.05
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
  constraint.periodicity: 3.99582e-07
  constraint.eigenvalue: -0.357198
  constraint.phase_velocity: -0.693171
  constraint.torque_q31: -0.922081
  constraint.torque_q32: -0.95568
  constraint.torque_q41: -0.976707
  constraint.torque_q42: -0.984677
  constraint.normal_force: -0.888546
  constraint.friction+: -0.103399
  constraint.friction-: -0.408547
  constraint.torso: -0.784428
  constraint.contact_pull: 3.37621e-06
  constraint.reach: -0.4
  constraint.clearance: -0.0270945
  constraint.corner_previous_front: 1.13505e-07
  constraint.corner_current_front: -1.39783
  constraint.clearance_mid: -0.788987
  constraint.swing_descent: -4.37545
  constraint.touchdown_forward: -4.3767e-10
  constraint.impact_friction+: -0.726456
  constraint.impact_friction-: -0.244014
  constraint.liftoff: -0.323982
  constraint.speed_min: -0.482406
