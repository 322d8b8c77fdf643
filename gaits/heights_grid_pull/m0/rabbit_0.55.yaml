format: rcbf-gait-1
model:
  file: models/rabbit.yaml
  load_mass: 0
  rotor_inertia: false
  femur_length: 0.40000000000000002
  tibia_length: 0.40000000000000002
phase:
  theta_plus: -0.34774524368967746
  theta_minus: 0.35505122275018408
bezier:
  degree: 5
  coefficients:
    q31: [-0.68413204759603097, -1.1073636139752938, -0.79122135186910836, 0.84397356931316181, 0.12375616367996189, 0.087855866733845767]
    q32: [0.087855866733845767, -0.20712322726365107, -0.54462148205356931, -0.22055144760496279, -0.61769704711448836, -0.68413204759603097]
    q41: [0.14654439396667154, 0.53811794588780415, 0, 0, 0, 0.0081614981866411293]
    q42: [0.0081614981866411293, 0.10650103301809752, 0.83786098385224617, 1.6216047808709402, 0.079119803274410094, 0.14654439396667154]
properties:
  dtheta_plus: 0.77358819955393965
  step_length: 0.55000000000000004
  step_duration: 1.2962674921283059
  speed: 0.42429514227574294
  max_abs_torque: 33.571715533058182
  min_normal_force_mg: 0.67110413050654572
  max_friction_ratio: 0.46116971116889333
  swing_clearance_mid: 0.068910715897887775
  cost_of_transport: 0.12676904747964313
  torque_cost: 770.87754564331431
  zero_dynamics_eigenvalue: 0.60891655561578506
  impact_friction_ratio: 0.26424460817459394
  liftoff_velocity: 0.33886374500411853
provenance:
  command: rcbf gait library --clearance-floor 0.06 --descent-rate 0.1 --speed-min 0.3 --friction 0.5 --torso-max 0.6 --reach-r1 0.5 --touchdown-forward 0 --contact-pull-mass 200 --step-first 0.3 --step-spacing 0.05 --step-count 8 --max-seconds 60 --height-min -0.2 --height-max 0.2 --height-spacing 0.05 --out gaits/heights_grid_pull --loads 0,5,10,15,20 (load 0 kg) (step 0.55 m, degree 5, started from rabbit_0.50.yaml)
  rcbf_version: 0.1.0
  git: 36f80cc-dirty
  date: 2026-12-22T13:43:14Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 770.876
  max_constraint_violation: 2.48046e-06
  feasible: true
  evaluations: 5406
  seconds: 1.28378
  nlopt_status: 3
  settings.step_length: 0.55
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
  constraint.periodicity: -1.0855e-06
  constraint.eigenvalue: -0.291083
  constraint.phase_velocity: -1.93397
  constraint.torque_q31: -0.950365
  constraint.torque_q32: -0.989477
  constraint.torque_q41: -0.994887
  constraint.torque_q42: -0.978836
  constraint.normal_force: -0.471104
  constraint.friction+: -0.0260589
  constraint.friction-: -0.234737
  constraint.torso: -0.242734
  constraint.contact_pull: 2.48046e-06
  constraint.reach: -0.4
  constraint.clearance: -1.69242e-06
  constraint.clearance_mid: -0.378214
  constraint.swing_descent: -4.35136
  constraint.touchdown_forward: 3.16098e-12
  constraint.impact_friction+: -0.738884
  constraint.impact_friction-: -0.227932
  constraint.liftoff: -0.286061
  constraint.speed_min: -0.414349
