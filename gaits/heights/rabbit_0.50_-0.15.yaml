format: rcbf-gait-1
model:
  file: models/rabbit.yaml
  load_mass: 0
  rotor_inertia: false
  femur_length: 0.40000000000000002
  tibia_length: 0.40000000000000002
phase:
  theta_plus: -0.12863531101499937
  theta_minus: 0.55513170954614377
bezier:
  degree: 5
  coefficients:
    q31: [-0.050049579150219209, 0.15899080023827911, 0.20515955329571647, 0.44084127314204147, 0.35123609407245809, 0.36926549764411298]
    q32: [0.36926549764411298, 0.28596531188005969, -0.22400568439862578, -0.41403745901307626, -0.30114941585751953, -0.050049579150219209]
    q41: [0.14892142267182748, -0.02172469891910353, 2.8475871258150289e-17, 0.020370033725195181, 0.43139763610751708, 0.67782531020544934]
    q42: [0.67782531020544934, 1.0113100572237146, 1.8, 1.8, 1.0600329348791178, 0.14892142267182748]
properties:
  dtheta_plus: 1.0840206108580523
  step_length: 0.49999999999999994
  step_height: -0.14999999999999999
  step_duration: 0.58245026258456856
  speed: 0.85844239777881926
  max_abs_torque: 22.124906960378397
  min_normal_force_mg: 0.19540568215989115
  max_friction_ratio: 0.44238751236777629
  swing_clearance_mid: 0.23995237445522255
  cost_of_transport: 0.17206661724126388
  torque_cost: 111.24999665703957
  zero_dynamics_eigenvalue: 0.31144273556632313
  impact_friction_ratio: 0.25945682187164404
  liftoff_velocity: 0.75372597430166988
provenance:
  command: rcbf gait library --clearance-floor 0.06 --descent-rate 0.1 --step-first 0.3 --step-spacing 0.05 --step-count 8 --max-seconds 60 --height-min -0.2 --height-max 0.2 --height-spacing 0.05 --out gaits/heights (step 0.5 m, height -0.15 m, degree 5, started from rabbit_0.50_-0.10.yaml)
  rcbf_version: 0.1.0
  git: 90ac1b8-dirty
  date: 2026-12-22T07:15:55Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 111.25
  max_constraint_violation: 5.42706e-06
  feasible: true
  evaluations: 698
  seconds: 0.110497
  nlopt_status: 3
  settings.step_length: 0.5
  settings.step_height: -0.15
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
  constraint.periodicity: -5.42706e-06
  constraint.eigenvalue: -0.588557
  constraint.phase_velocity: -17.1497
  constraint.torque_q31: -0.997595
  constraint.torque_q32: -0.996118
  constraint.torque_q41: -0.988138
  constraint.torque_q42: -0.978244
  constraint.normal_force: 2.68219e-06
  constraint.friction+: -0.0577491
  constraint.friction-: -0.154108
  constraint.clearance: -5.73369e-08
  constraint.corner_previous_front: -0.128388
  constraint.corner_current_front: -3.39888
  constraint.clearance_mid: -3.79905
  constraint.swing_descent: -5.41559
  constraint.impact_friction+: -0.831912
  constraint.impact_friction-: -0.329629
  constraint.liftoff: -0.316706
