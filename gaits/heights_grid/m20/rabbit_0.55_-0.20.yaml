format: rcbf-gait-1
model:
  file: models/rabbit.yaml
  load_mass: 20
  load_position: 0.23999999999999999
  rotor_inertia: false
  femur_length: 0.40000000000000002
  tibia_length: 0.40000000000000002
phase:
  theta_plus: -0.13108965627715813
  theta_minus: 0.64533961597078915
bezier:
  degree: 5
  coefficients:
    q31: [-0.087659255792040508, 0.14354557110107194, -0.062344088778571255, 0.31335117244989641, 0.29569734758553629, 0.35855965026373915]
    q32: [0.35855965026373915, 0.24312302156792157, -0.74946802310940719, -0.50892090627482123, -0.44834960788517253, -0.087659255792040508]
    q41: [0.11351248219770256, -0.11561811616605534, 2.3430102608801322e-17, 0.17311067439206668, 0.53889370235140199, 0.77393321458203779]
    q42: [0.77393321458203779, 1.1360516332322981, 1.8, 1.8, 1.2783996679584417, 0.11351248219770256]
properties:
  dtheta_plus: 0.99222777998171718
  step_length: 0.55000000000000004
  step_height: -0.20000000000000001
  step_duration: 0.64336655524076325
  speed: 0.85487813365458021
  max_abs_torque: 40.924858149608397
  min_normal_force_mg: 0.19923236777965567
  max_friction_ratio: 0.33995500212400809
  swing_clearance_mid: 0.23473898214809627
  cost_of_transport: 0.28308324399024626
  torque_cost: 234.75660499092083
  zero_dynamics_eigenvalue: 0.25421811867572269
  impact_friction_ratio: 0.19799656580684588
  liftoff_velocity: 0.71243984353624845
provenance:
  command: rcbf gait library --clearance-floor 0.06 --descent-rate 0.1 --speed-min 0.3 --friction 0.5 --torso-max 0.6 --step-first 0.35 --step-spacing 0.05 --step-count 7 --max-seconds 60 --height-min -0.2 --height-max 0.2 --height-spacing 0.05 --out gaits/heights_grid/m20 (step 0.55 m, height -0.2 m, degree 5, started from rabbit_0.55_-0.15.yaml)
  rcbf_version: 0.1.0
  git: 5f7d850-dirty
  date: 2026-12-22T10:33:51Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 234.757
  max_constraint_violation: 1.60133e-06
  feasible: true
  evaluations: 580
  seconds: 0.098654
  nlopt_status: 3
  settings.step_length: 0.55
  settings.step_height: -0.2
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
  constraint.periodicity: 5.24543e-07
  constraint.eigenvalue: -0.645782
  constraint.phase_velocity: -13.0895
  constraint.torque_q31: -0.993974
  constraint.torque_q32: -0.985069
  constraint.torque_q41: -0.99028
  constraint.torque_q42: -0.925563
  constraint.normal_force: 1.60133e-06
  constraint.friction+: -0.0747821
  constraint.friction-: -0.0842569
  constraint.torso: -0.833022
  constraint.clearance: 4.42587e-07
  constraint.corner_previous_front: -1.1092e-07
  constraint.corner_current_front: -3.99946
  constraint.clearance_mid: -3.69478
  constraint.swing_descent: -5.30917
  constraint.impact_friction+: -0.684704
  constraint.impact_friction-: -0.296252
  constraint.liftoff: -0.2573
  constraint.speed_min: -1.84959
