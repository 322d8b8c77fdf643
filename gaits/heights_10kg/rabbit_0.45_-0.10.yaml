format: rcbf-gait-1
model:
  file: models/rabbit.yaml
  load_mass: 10
  load_position: 0.23999999999999999
  rotor_inertia: false
  femur_length: 0.40000000000000002
  tibia_length: 0.40000000000000002
phase:
  theta_plus: -0.14890471490838036
  theta_minus: 0.44822843377432375
bezier:
  degree: 5
  coefficients:
    q31: [-0.15136988676908983, 0.066506975112008371, 0.078957174610581937, 0.16583330286095985, 0.19539626689269829, 0.2136999867651255]
    q32: [0.2136999867651255, 0.097977486939088393, -0.39193633061448374, -0.77292078224739358, -0.45430624762712596, -0.15136988676908983]
    q41: [0.12897211692809921, -0.059541396926698048, 0, 6.356123324795449e-17, 0.31403279358632918, 0.59309866722507676]
    q42: [0.59309866722507676, 1.0113370641996882, 1.8, 1.8, 0.99514395580872761, 0.12897211692809921]
properties:
  dtheta_plus: 0.99042662048883301
  step_length: 0.45000000000000001
  step_height: -0.10000000000000001
  step_duration: 0.60787999907673373
  speed: 0.7402776875098267
  max_abs_torque: 16.017342380817546
  min_normal_force_mg: 0.19049734069957769
  max_friction_ratio: 0.35441361844433272
  swing_clearance_mid: 0.22357370406673716
  cost_of_transport: 0.16069374077993931
  torque_cost: 83.853144905972684
  zero_dynamics_eigenvalue: 0.36249447089786874
  impact_friction_ratio: 0.23827888050185075
  liftoff_velocity: 0.76782064364898972
provenance:
  command: rcbf gait library --clearance-floor 0.06 --descent-rate 0.1 --friction 0.5 --step-first 0.3 --step-spacing 0.05 --step-count 8 --max-seconds 60 --height-min -0.2 --height-max 0.2 --height-spacing 0.05 --out /tmp/heights_m10f (step 0.45 m, height -0.1 m, degree 5, started from rabbit_0.45_-0.05.yaml)
  rcbf_version: 0.1.0
  git: 1920049-dirty
  date: 2026-12-22T08:05:32Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 83.8528
  max_constraint_violation: 7.19862e-06
  feasible: true
  evaluations: 646
  seconds: 0.191219
  nlopt_status: 3
  settings.step_length: 0.45
  settings.step_height: -0.1
  settings.stone_width: 0.05
  settings.corner_clearance: 0.02
  settings.speed: free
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
  constraint.periodicity: -5.7181e-06
  constraint.eigenvalue: -0.537506
  constraint.phase_velocity: -11.4534
  constraint.torque_q31: -0.998247
  constraint.torque_q32: -0.992044
  constraint.torque_q41: -0.996403
  constraint.torque_q42: -0.988598
  constraint.normal_force: 7.19862e-06
  constraint.friction+: -0.0430309
  constraint.friction-: -0.153775
  constraint.clearance: -3.49365e-07
  constraint.corner_previous_front: -0.240401
  constraint.corner_current_front: -3.29993
  constraint.clearance_mid: -3.47147
  constraint.swing_descent: -4.95436
  constraint.impact_friction+: -0.718173
  constraint.impact_friction-: -0.254593
  constraint.liftoff: -0.376375
