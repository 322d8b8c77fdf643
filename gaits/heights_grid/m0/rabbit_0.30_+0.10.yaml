format: rcbf-gait-1
model:
  file: models/rabbit.yaml
  load_mass: 0
  rotor_inertia: false
  femur_length: 0.40000000000000002
  tibia_length: 0.40000000000000002
phase:
  theta_plus: -0.27839464271742942
  theta_minus: 0.14573840809551708
bezier:
  degree: 5
  coefficients:
    q31: [-1.1969099202891733, -1.9135405479513268, -0.44491920167666787, -0.35482586546390493, -0.073913772952405962, -0.51744340916980713]
    q32: [-0.51744340916980713, -1.4637141110900282, -0.36943073987271519, -1.5, -1.5, -1.1969099202891733]
    q41: [1.0809620747388422, 1.6001756046088653, 0, 0.26862932147186724, 1.9999999999999999e-06, 0.57029515412600285]
    q42: [0.57029515412600285, 1.6208123419005307, 1.8, 0.2599292741815224, 1.8, 1.0809620747388422]
properties:
  dtheta_plus: 0.26871638398226794
  step_length: 0.29999999999999993
  step_height: 0.10000000000000001
  step_duration: 0.99998854540582671
  speed: 0.30000343641761468
  max_abs_torque: 67.865490250178198
  min_normal_force_mg: 0.31578864770189485
  max_friction_ratio: 0.17692407899279061
  swing_clearance_mid: 0.13559543714419081
  cost_of_transport: 0.85109089263018511
  torque_cost: 6846.505613395404
  zero_dynamics_eigenvalue: 0.35736829273324072
  impact_friction_ratio: 0.19130393907275642
  liftoff_velocity: 0.13831964717018824
provenance:
  command: rcbf gait library --clearance-floor 0.06 --descent-rate 0.1 --speed-min 0.3 --friction 0.5 --torso-max 0.6 --step-first 0.3 --step-spacing 0.05 --step-count 8 --max-seconds 60 --height-min -0.2 --height-max 0.2 --height-spacing 0.05 --out gaits/heights_grid/m0 (step 0.3 m, height 0.1 m, degree 5, started from rabbit_0.30_+0.05.yaml)
  rcbf_version: 0.1.0
  git: 5f7d850-dirty
  date: 2026-12-22T10:31:39Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 6846.45
  max_constraint_violation: 4.02376e-06
  feasible: true
  evaluations: 2958
  seconds: 0.728005
  nlopt_status: 3
  settings.step_length: 0.3
  settings.step_height: 0.1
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
  constraint.periodicity: 4.02376e-06
  constraint.eigenvalue: -0.542632
  constraint.phase_velocity: -0.805201
  constraint.torque_q31: -0.855711
  constraint.torque_q32: -0.971694
  constraint.torque_q41: -0.795302
  constraint.torque_q42: -0.993176
  constraint.normal_force: -0.11579
  constraint.friction+: -0.137829
  constraint.friction-: -0.177961
  constraint.torso: -0.0306875
  constraint.clearance: 1.23778e-06
  constraint.corner_current_back: -2.22751
  constraint.corner_target_near: -1.38879
  constraint.clearance_mid: -1.71191
  constraint.swing_descent: -28.525
  constraint.impact_friction+: -0.303198
  constraint.impact_friction-: -0.678991
  constraint.liftoff: -0.260551
  constraint.speed_min: 3.59653e-06
