format: rcbf-gait-1
model:
  file: models/rabbit.yaml
  load_mass: 10
  load_position: 0.23999999999999999
  rotor_inertia: false
  femur_length: 0.40000000000000002
  tibia_length: 0.40000000000000002
phase:
  theta_plus: -0.41392898846234194
  theta_minus: 0.43051250909959571
bezier:
  degree: 5
  coefficients:
    q31: [-0.99977792691212697, -1.0305834186975646, -0.43097592940592477, 0.0059782031587893069, -0.55296677519884119, -0.097728435928536028]
    q32: [-0.097728435928536028, 0.21148047572178036, 0.095396180637650652, -0.65443413092469049, -1.5, -0.99977792691212697]
    q41: [0.31475922160515335, 0.55298683695172557, 0, 0, 0.54653536662751268, 0.19954323476184688]
    q42: [0.19954323476184688, -0.31673003911013542, 1.4974326637912869, 1.2593292463329304, 1.3513293189740954, 0.31475922160515335]
properties:
  dtheta_plus: 1.2284699722637347
  step_length: 0.64999999999999991
  step_duration: 1.0749181195196555
  speed: 0.60469722130134229
  max_abs_torque: 71.269481265528611
  min_normal_force_mg: 0.58049223267191141
  max_friction_ratio: 0.49997235910928273
  swing_clearance_mid: 0.16763719806234645
  cost_of_transport: 0.2528602911996668
  torque_cost: 1231.6761560778907
  zero_dynamics_eigenvalue: 0.51137445850820618
  impact_friction_ratio: 0.49999796029782712
  liftoff_velocity: 0.47309805561640766
provenance:
  command: rcbf gait library --clearance-floor 0.06 --descent-rate 0.1 --speed-min 0.3 --friction 0.5 --torso-max 0.6 --step-first 0.3 --step-spacing 0.05 --step-count 8 --max-seconds 60 --height-min -0.2 --height-max 0.2 --height-spacing 0.05 --out gaits/heights_grid/m10 (step 0.65 m, degree 5, started from rabbit_0.60.yaml)
  rcbf_version: 0.1.0
  git: 5f7d850-dirty
  date: 2026-12-22T10:32:46Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 1231.67
  max_constraint_violation: 5.35209e-06
  feasible: true
  evaluations: 4318
  seconds: 1.05196
  nlopt_status: 3
  settings.step_length: 0.65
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
  constraint.periodicity: -5.35209e-06
  constraint.eigenvalue: -0.388626
  constraint.phase_velocity: -4.43126
  constraint.torque_q31: -0.77425
  constraint.torque_q32: -0.80726
  constraint.torque_q41: -0.980041
  constraint.torque_q42: -0.968613
  constraint.normal_force: -0.380489
  constraint.friction+: -1.60356e-05
  constraint.friction-: -0.256229
  constraint.torso: -0.255949
  constraint.clearance: -0.0879999
  constraint.clearance_mid: -2.35274
  constraint.swing_descent: -2.63763
  constraint.impact_friction+: -0.894426
  constraint.impact_friction-: -1.82437e-06
  constraint.liftoff: -0.217794
  constraint.speed_min: -1.01571
