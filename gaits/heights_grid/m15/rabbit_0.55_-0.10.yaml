format: rcbf-gait-1
model:
  file: models/rabbit.yaml
  load_mass: 15
  load_position: 0.23999999999999999
  rotor_inertia: false
  femur_length: 0.40000000000000002
  tibia_length: 0.40000000000000002
phase:
  theta_plus: -0.19319896628238789
  theta_minus: 0.52595302398370336
bezier:
  degree: 5
  coefficients:
    q31: [-0.20558207843209436, 0.032509204692826671, 0.1054016910243107, 0.11848556374153726, 0.32532618468108726, 0.42265147200341963]
    q32: [0.42265147200341963, 0.30038135712031877, -0.20218512224252233, -0.88390761486006819, -0.59716352841402609, -0.20558207843209436]
    q41: [0.13091103380419983, -0.052497550282609884, 0, 0, 0.084817666075860623, 0.31274791346535441]
    q42: [0.31274791346535441, 0.7730917364662071, 1.8, 1.8, 1.1793244415467108, 0.13091103380419983]
properties:
  dtheta_plus: 1.1816094334225882
  step_length: 0.55000000000000004
  step_height: -0.10000000000000001
  step_duration: 0.63977262636910337
  speed: 0.85968041977883736
  max_abs_torque: 25.155291970244857
  min_normal_force_mg: 0.19999997386811372
  max_friction_ratio: 0.50004701904028481
  swing_clearance_mid: 0.22854293431053552
  cost_of_transport: 0.162208971016187
  torque_cost: 92.186606420819544
  zero_dynamics_eigenvalue: 0.38223540513349419
  impact_friction_ratio: 0.28851614086610472
  liftoff_velocity: 0.76689075450067024
provenance:
  command: rcbf gait library --clearance-floor 0.06 --descent-rate 0.1 --speed-min 0.3 --friction 0.5 --torso-max 0.6 --step-first 0.35 --step-spacing 0.05 --step-count 7 --max-seconds 60 --height-min -0.2 --height-max 0.2 --height-spacing 0.05 --out gaits/heights_grid/m15 (step 0.55 m, height -0.1 m, degree 5, started from rabbit_0.55_-0.05.yaml)
  rcbf_version: 0.1.0
  git: 5f7d850-dirty
  date: 2026-12-22T10:33:31Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 92.1866
  max_constraint_violation: 9.41585e-06
  feasible: true
  evaluations: 477
  seconds: 0.0761371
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
  constraint.periodicity: 5.85436e-07
  constraint.eigenvalue: -0.517765
  constraint.phase_velocity: -15.3645
  constraint.torque_q31: -0.996952
  constraint.torque_q32: -0.995778
  constraint.torque_q41: -0.999353
  constraint.torque_q42: -0.971876
  constraint.normal_force: -2.59612e-07
  constraint.friction+: 9.41585e-06
  constraint.friction-: -0.20001
  constraint.torso: -0.911546
  constraint.clearance: 8.22249e-07
  constraint.corner_previous_front: -0.259545
  constraint.corner_current_front: -3.47814
  constraint.clearance_mid: -3.57086
  constraint.swing_descent: -3.56053
  constraint.impact_friction+: -0.757614
  constraint.impact_friction-: -0.203196
  constraint.liftoff: -0.332546
  constraint.speed_min: -1.8656
