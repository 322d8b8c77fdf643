format: rcbf-gait-1
model:
  file: models/rabbit.yaml
  load_mass: 0
  rotor_inertia: false
  femur_length: 0.40000000000000002
  tibia_length: 0.40000000000000002
phase:
  theta_plus: -0.17047177479130779
  theta_minus: 0.20944423789775865
bezier:
  degree: 5
  coefficients:
    q31: [-0.31757569086383919, -0.10156018955476373, -0.018527501100486916, 0.085489574836718082, 0.10397634227559924, 0.12698751761609797]
    q32: [0.12698751761609797, 0.096364052259450036, -0.36036821221240267, -0.7521004559690414, -0.64038537937121187, -0.31757569086383919]
    q41: [0.29539342583552447, 0.042340827810110948, 0, 0, 3.3595941902330199e-16, 0.166099034253783]
    q42: [0.166099034253783, 0.38000171574074559, 1.6916109273386408, 1.8, 1.1179586755231576, 0.29539342583552447]
properties:
  dtheta_plus: 0.8152664933047058
  step_length: 0.29999999999999999
  step_duration: 0.71457434912354656
  speed: 0.41983035126850238
  max_abs_torque: 13.657283220752827
  min_normal_force_mg: 0.63586045588357942
  max_friction_ratio: 0.34341678607526843
  swing_clearance_mid: 0.1884312880683045
  cost_of_transport: 0.13838479465592191
  torque_cost: 89.233271320140304
  zero_dynamics_eigenvalue: 0.68025657040899679
  impact_friction_ratio: 0.33741604792468693
  liftoff_velocity: 0.45317034459703209
provenance:
  command: rcbf gait library --clearance-floor 0.06 --descent-rate 0.1 --out gaits/library (step 0.3 m, degree 5, started from rabbit_0.35.yaml)
  rcbf_version: 0.1.0
  git: c1e80fb-dirty
  date: 2026-12-13T13:41:12Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 89.2327
  max_constraint_violation: 4.2456e-06
  feasible: true
  evaluations: 615
  seconds: 0.160605
  nlopt_status: 3
  settings.step_length: 0.3
  settings.speed: free
  settings.degree: 5
  settings.torque_limit: 150
  settings.min_normal_fraction: 0.2
  settings.friction: 0.6
  settings.clearance_mid: 0.05
  settings.clearance_floor: 0.06
  settings.max_eigenvalue: 0.9
  settings.samples: 26
  settings.steps: 100
  settings.final_steps: 400
  settings.final_samples: 201
  constraint.periodicity: -4.2456e-06
  constraint.eigenvalue: -0.219743
  constraint.phase_velocity: -2.7287
  constraint.torque_q31: -0.994418
  constraint.torque_q32: -0.998311
  constraint.torque_q41: -0.997204
  constraint.torque_q42: -0.99171
  constraint.normal_force: -0.435857
  constraint.friction+: -0.175483
  constraint.friction-: -0.342595
  constraint.clearance: -7.24994e-07
  constraint.clearance_mid: -2.76863
  constraint.swing_descent: -5.55269
  constraint.impact_friction+: -0.888217
  constraint.impact_friction-: -0.248803
  constraint.liftoff: -0.435019
