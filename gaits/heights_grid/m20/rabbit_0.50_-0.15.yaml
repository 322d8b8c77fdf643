format: rcbf-gait-1
model:
  file: models/rabbit.yaml
  load_mass: 20
  load_position: 0.23999999999999999
  rotor_inertia: false
  femur_length: 0.40000000000000002
  tibia_length: 0.40000000000000002
phase:
  theta_plus: -0.13812585400851238
  theta_minus: 0.54650695338417787
bezier:
  degree: 5
  coefficients:
    q31: [-0.10069606148798564, 0.11630401719441609, -0.049320829449594233, 0.29256618349271818, 0.24792560889255247, 0.28580873263461531]
    q32: [0.28580873263461531, 0.16506379812952043, -0.6860868547245792, -0.59552494793829958, -0.43535512707615309, -0.10069606148798564]
    q41: [0.11124598605085682, -0.083154092717042646, 0, 0.03205831164630308, 0.44516792856793419, 0.7075020125910354]
    q42: [0.7075020125910354, 1.1091622480629808, 1.8, 1.8, 1.1427138314291883, 0.11124598605085682]
properties:
  dtheta_plus: 0.97858305773669108
  step_length: 0.5
  step_height: -0.14999999999999999
  step_duration: 0.63021434376608743
  speed: 0.79338086310771394
  max_abs_torque: 29.81166018047875
  min_normal_force_mg: 0.19328389814857075
  max_friction_ratio: 0.32301545290810874
  swing_clearance_mid: 0.23011003094127472
  cost_of_transport: 0.23790456632414064
  torque_cost: 173.45363780535391
  zero_dynamics_eigenvalue: 0.30247997145231531
  impact_friction_ratio: 0.20733925975111808
  liftoff_velocity: 0.74902376464271492
provenance:
  command: rcbf gait library --clearance-floor 0.06 --descent-rate 0.1 --speed-min 0.3 --friction 0.5 --torso-max 0.6 --reach-r1 0.5 --step-first 0.3 --step-spacing 0.05 --step-count 8 --max-seconds 60 --height-min -0.2 --height-max 0.2 --height-spacing 0.05 --out gaits/heights_grid --loads 0,5,10,15,20 (load 20 kg) (step 0.5 m, height -0.15 m, degree 5, started from rabbit_0.50_-0.10.yaml)
  rcbf_version: 0.1.0
  git: 1323ce1-dirty
  date: 2026-12-22T11:15:25Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 173.453
  max_constraint_violation: 6.92248e-06
  feasible: true
  evaluations: 665
  seconds: 0.107642
  nlopt_status: 3
  settings.step_length: 0.5
  settings.step_height: -0.15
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
  constraint.periodicity: -6.92248e-06
  constraint.eigenvalue: -0.59752
  constraint.phase_velocity: -11.5468
  constraint.torque_q31: -0.996946
  constraint.torque_q32: -0.98671
  constraint.torque_q41: -0.972635
  constraint.torque_q42: -0.960501
  constraint.normal_force: 5.22371e-06
  constraint.friction+: -0.0687761
  constraint.friction-: -0.124751
  constraint.torso: -0.844912
  constraint.reach: -0.4
  constraint.clearance: -4.71144e-08
  constraint.corner_previous_front: -0.0634942
  constraint.corner_current_front: -3.73938
  constraint.clearance_mid: -3.6022
  constraint.swing_descent: -5.11511
  constraint.impact_friction+: -0.692608
  constraint.impact_friction-: -0.286566
  constraint.liftoff: -0.312913
  constraint.speed_min: -1.64462
