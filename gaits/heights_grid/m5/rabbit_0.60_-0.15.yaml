format: rcbf-gait-1
model:
  file: models/rabbit.yaml
  load_mass: 5
  load_position: 0.23999999999999999
  rotor_inertia: false
  femur_length: 0.40000000000000002
  tibia_length: 0.40000000000000002
phase:
  theta_plus: -0.17219051557221671
  theta_minus: 0.62941146325992126
bezier:
  degree: 5
  coefficients:
    q31: [-0.16970119731144123, 0.059803725950988873, 0.17946719001635522, 0.28345467199187963, 0.41598863719701801, 0.52237215946743165]
    q32: [0.52237215946743165, 0.42056154727702505, -0.08899198544069041, -0.68430492630036133, -0.51339109554459927, -0.16970119731144123]
    q41: [0.14219998951824339, -0.017307735129636181, 1.6324442475958503e-17, 6.678586914930589e-16, 0.1716701258826468, 0.36125723362477358]
    q42: [0.36125723362477358, 0.76084685582869471, 1.8, 1.8, 1.2153183212318033, 0.14219998951824339]
properties:
  dtheta_plus: 1.2719796098020903
  step_length: 0.60000000000000009
  step_height: -0.14999999999999999
  step_duration: 0.60461368438924956
  speed: 0.99236920283418661
  max_abs_torque: 30.354821982549257
  min_normal_force_mg: 0.19883697464177288
  max_friction_ratio: 0.50004643829848072
  swing_clearance_mid: 0.24190023847908226
  cost_of_transport: 0.16239134206855943
  torque_cost: 97.171529160355178
  zero_dynamics_eigenvalue: 0.32610989984167782
  impact_friction_ratio: 0.29598474294364485
  liftoff_velocity: 0.79250492025161823
provenance:
  command: rcbf gait library --clearance-floor 0.06 --descent-rate 0.1 --speed-min 0.3 --friction 0.5 --torso-max 0.6 --step-first 0.3 --step-spacing 0.05 --step-count 8 --max-seconds 60 --height-min -0.2 --height-max 0.2 --height-spacing 0.05 --out gaits/heights_grid/m5 (step 0.6 m, height -0.15 m, degree 5, started from rabbit_0.60_-0.10.yaml)
  rcbf_version: 0.1.0
  git: 5f7d850-dirty
  date: 2026-12-22T10:32:38Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 97.1715
  max_constraint_violation: 9.64646e-06
  feasible: true
  evaluations: 461
  seconds: 0.117389
  nlopt_status: 3
  settings.step_length: 0.6
  settings.step_height: -0.15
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
  constraint.periodicity: 4.81767e-07
  constraint.eigenvalue: -0.57389
  constraint.phase_velocity: -22.6112
  constraint.torque_q31: -0.996751
  constraint.torque_q32: -0.995966
  constraint.torque_q41: -0.998866
  constraint.torque_q42: -0.959048
  constraint.normal_force: 1.48599e-06
  constraint.friction+: 9.64646e-06
  constraint.friction-: -0.170777
  constraint.torso: -0.877351
  constraint.clearance: 3.08956e-07
  constraint.corner_previous_front: -0.151201
  constraint.corner_current_front: -3.58707
  constraint.clearance_mid: -3.838
  constraint.swing_descent: -4.2003
  constraint.impact_friction+: -0.763253
  constraint.impact_friction-: -0.195626
  constraint.liftoff: -0.301677
  constraint.speed_min: -2.3079
