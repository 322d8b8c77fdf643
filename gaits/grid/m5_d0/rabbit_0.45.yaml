format: rcbf-gait-1
model:
  file: models/rabbit.yaml
  load_mass: 5
  load_position: 0
  rotor_inertia: false
  femur_length: 0.40000000000000002
  tibia_length: 0.40000000000000002
phase:
  theta_plus: -0.26862228006469319
  theta_minus: 0.30472658855708867
bezier:
  degree: 5
  coefficients:
    q31: [-0.63415362904209771, -0.50030687577343103, -0.27744359737436691, 0.067082952732548037, -0.056869019372850035, 0.065227328738486412]
    q32: [0.065227328738486412, 0.076289865017406172, 0.11638435256049721, -0.76095623890800701, -0.99758932703811853, -0.63415362904209771]
    q41: [0.29432759770960493, 0.19681481870462186, 0, 4.4064771498536839e-17, 1.2468494390172752e-16, 0.042263419392000429]
    q42: [0.042263419392000429, 0.15055093985659584, 0.30804653770835433, 1.8, 1.2346998323651439, 0.29432759770960493]
properties:
  dtheta_plus: 0.99124186995403163
  step_length: 0.45000000000000012
  step_duration: 0.89790915942486382
  speed: 0.5011642829083488
  max_abs_torque: 24.373664873344762
  min_normal_force_mg: 0.78365000344083602
  max_friction_ratio: 0.42971419006712114
  swing_clearance_mid: 0.0989375575173152
  cost_of_transport: 0.1418236470574577
  torque_cost: 237.92758605950701
  zero_dynamics_eigenvalue: 0.61059457745338264
  impact_friction_ratio: 0.39446297435855243
  liftoff_velocity: 0.46002624108896334
provenance:
  command: rcbf gait grid --clearance-floor 0.06 --descent-rate 0.1 --out gaits/grid (load 5 kg at 0 m) (step 0.45 m, degree 5, started from the neighbouring load's rabbit_0.45.yaml)
  rcbf_version: 0.1.0
  git: ac2c052-dirty
  date: 2026-12-17T05:56:31Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 237.926
  max_constraint_violation: 2.6019e-06
  feasible: true
  evaluations: 531
  seconds: 0.262872
  nlopt_status: 3
  settings.step_length: 0.45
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
  constraint.periodicity: -2.6019e-06
  constraint.eigenvalue: -0.289405
  constraint.phase_velocity: -3.50338
  constraint.torque_q31: -0.973597
  constraint.torque_q32: -0.979243
  constraint.torque_q41: -0.992476
  constraint.torque_q42: -0.994767
  constraint.normal_force: -0.583649
  constraint.friction+: -0.133444
  constraint.friction-: -0.399002
  constraint.clearance: -0.0290561
  constraint.clearance_mid: -0.978751
  constraint.swing_descent: -3.58862
  constraint.impact_friction+: -0.925091
  constraint.impact_friction-: -0.191199
  constraint.liftoff: -0.336699
