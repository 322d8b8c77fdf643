format: rcbf-gait-1
model:
  file: models/rabbit.yaml
  load_mass: 10
  load_position: 0.23999999999999999
  rotor_inertia: false
  femur_length: 0.40000000000000002
  tibia_length: 0.40000000000000002
phase:
  theta_plus: -0.25012666957890639
  theta_minus: 0.14099044577149694
bezier:
  degree: 5
  coefficients:
    q31: [-0.84584574915480049, -0.78132736410009385, -0.38953128119511982, 0.11055629490080507, -0.23161398018384752, -0.25275240665555027]
    q32: [-0.25275240665555027, -0.46146649330285472, -0.66537132262796683, -1.4953785175449565, -1.4999970000014999, -0.84584574915480049]
    q41: [0.62945254393476002, 0.47130018087007486, 0, 0, 3.493256353269218e-16, 0.22550008963706625]
    q42: [0.22550008963706625, 0.57612306211447895, 1.8, 1.7999999999999388, 1.7999999999999992, 0.62945254393476002]
properties:
  dtheta_plus: 0.55895440267955554
  step_length: 0.29999999999999993
  step_height: 0.050000000000000003
  step_duration: 0.99999828869982776
  speed: 0.30000051339093015
  max_abs_torque: 45.440921343915818
  min_normal_force_mg: 0.52910682345889815
  max_friction_ratio: 0.50001704297020921
  swing_clearance_mid: 0.22058816935237452
  cost_of_transport: 0.52291633106371305
  torque_cost: 2080.3987364523155
  zero_dynamics_eigenvalue: 0.56175350457580275
  impact_friction_ratio: 0.039463459531972202
  liftoff_velocity: 0.39985734028310171
provenance:
  command: rcbf gait library --clearance-floor 0.06 --descent-rate 0.1 --speed-min 0.3 --friction 0.5 --torso-max 0.6 --reach-r1 0.5 --step-first 0.3 --step-spacing 0.05 --step-count 8 --max-seconds 60 --height-min -0.2 --height-max 0.2 --height-spacing 0.05 --out gaits/heights_grid --loads 0,5,10,15,20 (load 10 kg) (step 0.3 m, height 0.05 m, degree 5, started from rabbit_0.30.yaml)
  rcbf_version: 0.1.0
  git: 1323ce1-dirty
  date: 2026-12-22T11:13:51Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 2080.4
  max_constraint_violation: 8.52554e-06
  feasible: true
  evaluations: 1412
  seconds: 0.230336
  nlopt_status: 3
  settings.step_length: 0.3
  settings.step_height: 0.05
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
  constraint.periodicity: 9.50334e-07
  constraint.eigenvalue: -0.338246
  constraint.phase_velocity: -1.01704
  constraint.torque_q31: -0.908228
  constraint.torque_q32: -0.928942
  constraint.torque_q41: -0.920635
  constraint.torque_q42: -0.936831
  constraint.normal_force: -0.329108
  constraint.friction+: 8.52554e-06
  constraint.friction-: -0.491504
  constraint.torso: -0.482665
  constraint.reach: -0.4
  constraint.clearance: 7.92103e-07
  constraint.corner_current_back: -3.77722
  constraint.corner_target_near: -1.81358
  constraint.clearance_mid: -3.41176
  constraint.swing_descent: -20.6896
  constraint.impact_friction+: -0.539044
  constraint.impact_friction-: -0.460178
  constraint.liftoff: -0.463638
  constraint.speed_min: 2.55523e-06
