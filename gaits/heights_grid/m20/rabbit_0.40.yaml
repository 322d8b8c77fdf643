format: rcbf-gait-1
model:
  file: models/rabbit.yaml
  load_mass: 20
  load_position: 0.23999999999999999
  rotor_inertia: false
  femur_length: 0.40000000000000002
  tibia_length: 0.40000000000000002
phase:
  theta_plus: -0.2398056091580637
  theta_minus: 0.26745619803641152
bezier:
  degree: 5
  coefficients:
    q31: [-0.43576158558313305, -0.23299039480553205, -0.036688997133600826, 0.039156009566925838, 0.01307545158970435, 0.17305186572011522]
    q32: [0.17305186572011522, 0.21813153270945895, 0.39086191858498692, -0.81476973415688447, -0.86628333438353666, -0.43576158558313305]
    q41: [0.24236383579112195, 0.064718137756457073, 3.8976009309669817e-17, 4.1837180726376436e-17, 6.2157395251888695e-18, 0.039260547573575867]
    q42: [0.039260547573575867, 0.14652533809721593, 0.19698334195321773, 1.8, 1.1861073058828038, 0.24236383579112195]
properties:
  dtheta_plus: 0.90427039453207181
  step_length: 0.39999999999999997
  step_duration: 0.97198796776455743
  speed: 0.41152772798201048
  max_abs_torque: 22.455925460618872
  min_normal_force_mg: 1.0521093742651682
  max_friction_ratio: 0.35900173751179415
  swing_clearance_mid: 0.087961128082172102
  cost_of_transport: 0.1716484796098128
  torque_cost: 258.7973368134065
  zero_dynamics_eigenvalue: 0.68131745714980696
  impact_friction_ratio: 0.33132425732016652
  liftoff_velocity: 0.41461442577353713
provenance:
  command: rcbf gait library --clearance-floor 0.06 --descent-rate 0.1 --speed-min 0.3 --friction 0.5 --torso-max 0.6 --step-first 0.35 --step-spacing 0.05 --step-count 7 --max-seconds 60 --height-min -0.2 --height-max 0.2 --height-spacing 0.05 --out gaits/heights_grid/m20 (step 0.4 m, degree 5, started from rabbit_0.45.yaml)
  rcbf_version: 0.1.0
  git: 5f7d850-dirty
  date: 2026-12-22T10:33:37Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 258.796
  max_constraint_violation: 3.42803e-06
  feasible: true
  evaluations: 615
  seconds: 0.104639
  nlopt_status: 3
  settings.step_length: 0.4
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
  constraint.periodicity: -3.42803e-06
  constraint.eigenvalue: -0.218683
  constraint.phase_velocity: -1.50831
  constraint.torque_q31: -0.977588
  constraint.torque_q32: -0.98081
  constraint.torque_q41: -0.99385
  constraint.torque_q42: -0.987824
  constraint.normal_force: -0.852106
  constraint.friction+: -0.148344
  constraint.friction-: -0.426343
  constraint.torso: -0.838275
  constraint.clearance: -3.84477e-07
  constraint.clearance_mid: -0.759223
  constraint.swing_descent: -3.29069
  constraint.impact_friction+: -0.789138
  constraint.impact_friction-: -0.160116
  constraint.liftoff: -0.31522
  constraint.speed_min: -0.371785
