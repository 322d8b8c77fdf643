format: rcbf-gait-1
model:
  file: models/rabbit.yaml
  load_mass: 10
  load_position: 0
  rotor_inertia: false
  femur_length: 0.40000000000000002
  tibia_length: 0.40000000000000002
phase:
  theta_plus: -0.27000654996678702
  theta_minus: 0.30306518246082587
bezier:
  degree: 5
  coefficients:
    q31: [-0.65917492015210888, -0.50966729625445106, -0.27387646676627586, 0.031635565019590951, -0.092868163011075769, 0.035737604381383459]
    q32: [0.035737604381383459, 0.055318809150334894, 0.16460691763481877, -0.81561313328459728, -1.0632080262796557, -0.65917492015210888]
    q41: [0.28120878920853587, 0.16213863785294352, 1.4936487040405205e-17, 6.1402333699594705e-17, 3.5776371632779869e-16, 0.03752720499677701]
    q42: [0.03752720499677701, 0.13735838705477929, 0.23614295338439867, 1.8, 1.3017560562886288, 0.28120878920853587]
properties:
  dtheta_plus: 0.99692628576806219
  step_length: 0.44999999999999996
  step_duration: 0.91357220564503538
  speed: 0.49257190315052729
  max_abs_torque: 25.716572226401272
  min_normal_force_mg: 0.93879070699735301
  max_friction_ratio: 0.41215937635266292
  swing_clearance_mid: 0.095831370126445103
  cost_of_transport: 0.1566122771904751
  torque_cost: 265.47322803005721
  zero_dynamics_eigenvalue: 0.61691560867258588
  impact_friction_ratio: 0.37161426032500605
  liftoff_velocity: 0.46827493156302724
provenance:
  command: rcbf gait grid --clearance-floor 0.06 --descent-rate 0.1 --out gaits/grid (load 10 kg at 0 m) (step 0.45 m, degree 5, started from the neighbouring load's rabbit_0.45.yaml)
  rcbf_version: 0.1.0
  git: ac2c052-dirty
  date: 2026-12-17T05:56:34Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 265.472
  max_constraint_violation: 2.25745e-06
  feasible: true
  evaluations: 585
  seconds: 0.273104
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
  constraint.periodicity: -2.25745e-06
  constraint.eigenvalue: -0.283084
  constraint.phase_velocity: -3.15911
  constraint.torque_q31: -0.970607
  constraint.torque_q32: -0.976812
  constraint.torque_q41: -0.992568
  constraint.torque_q42: -0.992716
  constraint.normal_force: -0.73879
  constraint.friction+: -0.176343
  constraint.friction-: -0.444181
  constraint.clearance: -0.0305906
  constraint.clearance_mid: -0.916627
  constraint.swing_descent: -3.65886
  constraint.impact_friction+: -0.910761
  constraint.impact_friction-: -0.214082
  constraint.liftoff: -0.346769
