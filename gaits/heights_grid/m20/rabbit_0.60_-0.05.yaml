format: rcbf-gait-1
model:
  file: models/rabbit.yaml
  load_mass: 20
  load_position: 0.23999999999999999
  rotor_inertia: false
  femur_length: 0.40000000000000002
  tibia_length: 0.40000000000000002
phase:
  theta_plus: -0.29975004411408007
  theta_minus: 0.47306679389105127
bezier:
  degree: 5
  coefficients:
    q31: [-0.44681015989746969, -0.34164452359679259, 0.069120730182125958, -0.0045973253755066225, 0.15087012709849798, 0.39039388247578288]
    q32: [0.39039388247578288, 0.30492920033601612, 0.42065363543670986, -1.0008106147438369, -0.90522700949913393, -0.44681015989746969]
    q41: [0.15319772283394165, 0.06916293795769729, 0, 3.6617911936161206e-18, 1.9883319166483228e-17, 0.024423314097699194]
    q42: [0.024423314097699194, 0.25341012029968996, 0.99248620337081317, 1.8, 1.2218810863445919, 0.15319772283394165]
properties:
  dtheta_plus: 0.97933041253198561
  step_length: 0.59999999999999998
  step_height: -0.050000000000000003
  step_duration: 1.0661887683017843
  speed: 0.56275212967744392
  max_abs_torque: 26.655610533997979
  min_normal_force_mg: 0.68807758785020534
  max_friction_ratio: 0.49999998774874471
  swing_clearance_mid: 0.16217055603826447
  cost_of_transport: 0.16071038401053206
  torque_cost: 304.74568757434605
  zero_dynamics_eigenvalue: 0.44999663058005851
  impact_friction_ratio: 0.38994927280003189
  liftoff_velocity: 0.53068586661682615
provenance:
  command: rcbf gait library --clearance-floor 0.06 --descent-rate 0.1 --speed-min 0.3 --friction 0.5 --torso-max 0.6 --reach-r1 0.5 --step-first 0.35 --step-spacing 0.05 --step-count 7 --max-seconds 60 --height-min -0.2 --height-max 0.2 --height-spacing 0.05 --out gaits/heights_grid/m20 --fallback gaits/heights_grid/m15 (step 0.6 m, height -0.05 m, degree 5, started from rabbit_0.60.yaml)
  rcbf_version: 0.1.0
  git: 62c4aaf-dirty
  date: 2026-12-22T10:59:13Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 304.744
  max_constraint_violation: 2.2792e-06
  feasible: true
  evaluations: 666
  seconds: 0.141335
  nlopt_status: 3
  settings.step_length: 0.6
  settings.step_height: -0.05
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
  constraint.periodicity: -2.2792e-06
  constraint.eigenvalue: -0.450003
  constraint.phase_velocity: -3.30844
  constraint.torque_q31: -0.968817
  constraint.torque_q32: -0.990042
  constraint.torque_q41: -0.999195
  constraint.torque_q42: -0.984595
  constraint.normal_force: -0.488077
  constraint.friction+: 5.20224e-08
  constraint.friction-: -0.431438
  constraint.torso: -0.791803
  constraint.reach: -0.4
  constraint.clearance: -5.45527e-09
  constraint.corner_previous_front: -0.743499
  constraint.corner_current_front: -2.35339
  constraint.clearance_mid: -2.24341
  constraint.swing_descent: -2.03584
  constraint.impact_friction+: -0.82914
  constraint.impact_friction-: -0.102531
  constraint.liftoff: -0.262631
  constraint.speed_min: -0.875854
