format: rcbf-gait-1
model:
  file: models/rabbit.yaml
  load_mass: 5
  load_position: 0.23999999999999999
  rotor_inertia: false
  femur_length: 0.40000000000000002
  tibia_length: 0.40000000000000002
phase:
  theta_plus: -0.32877825298180902
  theta_minus: 0.25747002726475499
bezier:
  degree: 5
  coefficients:
    q31: [-0.98743443087334692, -1.0589837804562912, -0.55773152041771135, 0.4140457383084522, -0.17027099800768239, -0.14810693827186264]
    q32: [-0.14810693827186264, -0.33788262960248228, -0.51602800557145789, -0.76747725337801764, -1.5, -0.98743443087334692]
    q41: [0.60591970064995282, 0.60777390296030176, 4.3758453704452973e-16, 0, 9.1642372333664155e-16, 0.099761275940112346]
    q42: [0.099761275940112346, 0.29690445048327635, 1.8, 1.7999999999999998, 1.8, 0.60591970064995282]
properties:
  dtheta_plus: 0.75696527935261182
  step_length: 0.45000000000000007
  step_height: 0.050000000000000003
  step_duration: 1.1868767400876303
  speed: 0.37914636356153997
  max_abs_torque: 44.366397095452363
  min_normal_force_mg: 0.65933460640935304
  max_friction_ratio: 0.45064794624942744
  swing_clearance_mid: 0.21678947968497636
  cost_of_transport: 0.28465936424158461
  torque_cost: 1318.6388586321771
  zero_dynamics_eigenvalue: 0.51834293084807814
  impact_friction_ratio: 0.24059805754833641
  liftoff_velocity: 0.33679511647184657
provenance:
  command: rcbf gait library --clearance-floor 0.06 --descent-rate 0.1 --speed-min 0.3 --friction 0.5 --torso-max 0.6 --reach-r1 0.5 --step-first 0.3 --step-spacing 0.05 --step-count 8 --max-seconds 60 --height-min -0.2 --height-max 0.2 --height-spacing 0.05 --out gaits/heights_grid --loads 0,5,10,15,20 (load 5 kg) (step 0.45 m, height 0.05 m, degree 5, started from rabbit_0.45.yaml)
  rcbf_version: 0.1.0
  git: 1323ce1-dirty
  date: 2026-12-22T11:14:19Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 1318.64
  max_constraint_violation: 2.68461e-06
  feasible: true
  evaluations: 513
  seconds: 0.0838569
  nlopt_status: 3
  settings.step_length: 0.45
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
  constraint.periodicity: -2.68461e-06
  constraint.eigenvalue: -0.381657
  constraint.phase_velocity: -1.42673
  constraint.torque_q31: -0.912555
  constraint.torque_q32: -0.943909
  constraint.torque_q41: -0.931924
  constraint.torque_q42: -0.977005
  constraint.normal_force: -0.459334
  constraint.friction+: -0.032539
  constraint.friction-: -0.344602
  constraint.torso: -0.291386
  constraint.reach: -0.4
  constraint.clearance: -1.23916e-09
  constraint.corner_current_back: -4.26028
  constraint.corner_target_near: -0.0746291
  constraint.clearance_mid: -3.33579
  constraint.swing_descent: -11.8755
  constraint.impact_friction+: -0.72005
  constraint.impact_friction-: -0.252205
  constraint.liftoff: -0.301146
  constraint.speed_min: -0.263846
