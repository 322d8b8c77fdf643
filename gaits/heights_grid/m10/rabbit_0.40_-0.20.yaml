format: rcbf-gait-1
model:
  file: models/rabbit.yaml
  load_mass: 10
  load_position: 0.23999999999999999
  rotor_inertia: false
  femur_length: 0.40000000000000002
  tibia_length: 0.40000000000000002
phase:
  theta_plus: -0.094190730635325445
  theta_minus: 0.49998438760680636
bezier:
  degree: 5
  coefficients:
    q31: [-0.024486990908841016, 0.18063084565633819, 0.00031006969500792394, 0.32484036746028672, 0.12709388148673351, 0.074408594166181868]
    q32: [0.074408594166181868, -0.078072552398585626, -0.75160265212603983, -0.30660285885209304, -0.2764875144688746, -0.024486990908841016]
    q41: [0.12973802292014422, -0.1842535774315793, 1.9064379820547514e-17, 0.31812704134509123, 0.81714790942771542, 1.120297089254362]
    q42: [1.120297089254362, 1.485566199833652, 1.8, 1.8, 1.0986934646982007, 0.12973802292014422]
properties:
  dtheta_plus: 0.62551262035391131
  step_length: 0.40000000000000008
  step_height: -0.20000000000000001
  step_duration: 0.70477887564775976
  speed: 0.56755390069312373
  max_abs_torque: 30.954133651720774
  min_normal_force_mg: 0.19999528374580278
  max_friction_ratio: 0.24656160931607174
  swing_clearance_mid: 0.2425627834673931
  cost_of_transport: 0.36056394866300184
  torque_cost: 310.3854651253011
  zero_dynamics_eigenvalue: 0.21656766648098466
  impact_friction_ratio: 0.15855172848182844
  liftoff_velocity: 0.62073538763772773
provenance:
  command: rcbf gait library --clearance-floor 0.06 --descent-rate 0.1 --speed-min 0.3 --friction 0.5 --torso-max 0.6 --reach-r1 0.5 --step-first 0.3 --step-spacing 0.05 --step-count 8 --max-seconds 60 --height-min -0.2 --height-max 0.2 --height-spacing 0.05 --out gaits/heights_grid --loads 0,5,10,15,20 (load 10 kg) (step 0.4 m, height -0.2 m, degree 5, started from rabbit_0.40_-0.15.yaml)
  rcbf_version: 0.1.0
  git: 1323ce1-dirty
  date: 2026-12-22T11:13:59Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 310.385
  max_constraint_violation: 5.12478e-06
  feasible: true
  evaluations: 833
  seconds: 0.135644
  nlopt_status: 3
  settings.step_length: 0.4
  settings.step_height: -0.2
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
  constraint.periodicity: -1.86153e-06
  constraint.eigenvalue: -0.683432
  constraint.phase_velocity: -4.80684
  constraint.torque_q31: -0.993315
  constraint.torque_q32: -0.991737
  constraint.torque_q41: -0.988346
  constraint.torque_q42: -0.957415
  constraint.normal_force: 5.12478e-06
  constraint.friction+: -0.102167
  constraint.friction-: -0.0649316
  constraint.torso: -0.754169
  constraint.reach: -0.4
  constraint.clearance: -1.12979e-06
  constraint.corner_previous_front: -0.112429
  constraint.corner_current_front: -3.63289
  constraint.clearance_mid: -3.85126
  constraint.swing_descent: -7.76908
  constraint.impact_friction+: -0.650427
  constraint.impact_friction-: -0.337236
  constraint.liftoff: -0.278672
  constraint.speed_min: -0.891849
