format: rcbf-gait-1
model:
  file: models/rabbit.yaml
  load_mass: 5
  load_position: 0.41999999999999998
  rotor_inertia: false
  femur_length: 0.40000000000000002
  tibia_length: 0.40000000000000002
phase:
  theta_plus: -0.30271322809971979
  theta_minus: 0.33664155630629822
bezier:
  degree: 5
  coefficients:
    q31: [-0.64445153301780311, -0.56838329957175127, -0.22040502582441152, 0.082979172000903115, -0.029536974753652405, 0.12764655393923538]
    q32: [0.12764655393923538, 0.11615948193867237, 0.375765347534954, -0.76015675519274872, -1.0179707902206754, -0.64445153301780311]
    q41: [0.30132950113580176, 0.30714711265474143, 4.1115150264643274e-17, 9.3635863650225438e-20, 1.0786740145510918e-19, 0.035842896033760729]
    q42: [0.035842896033760729, 0.17576061845585672, 1.5028022214579707e-16, 1.8, 1.1970947233803115, 0.30132950113580176]
properties:
  dtheta_plus: 0.96532336591362833
  step_length: 0.49999999999999989
  step_duration: 0.99484517150159091
  speed: 0.50259076922021362
  max_abs_torque: 31.004959877073727
  min_normal_force_mg: 0.57270787606881768
  max_friction_ratio: 0.55699670907068721
  swing_clearance_mid: 0.084996421711076908
  cost_of_transport: 0.14899105796494769
  torque_cost: 373.37899045836014
  zero_dynamics_eigenvalue: 0.56605633380908582
  impact_friction_ratio: 0.41021333879568089
  liftoff_velocity: 0.44639166177096745
provenance:
  command: rcbf gait grid --clearance-floor 0.06 --descent-rate 0.1 --out gaits/grid (load 5 kg at 0.42 m) (step 0.5 m, degree 5, started from the neighbouring load's rabbit_0.50.yaml)
  rcbf_version: 0.1.0
  git: ac2c052-dirty
  date: 2026-12-17T05:56:49Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 373.377
  max_constraint_violation: 4.00716e-06
  feasible: true
  evaluations: 700
  seconds: 0.458657
  nlopt_status: 3
  settings.step_length: 0.5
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
  constraint.periodicity: -4.00716e-06
  constraint.eigenvalue: -0.333944
  constraint.phase_velocity: -3.12749
  constraint.torque_q31: -0.957275
  constraint.torque_q32: -0.964679
  constraint.torque_q41: -0.987346
  constraint.torque_q42: -0.994974
  constraint.normal_force: -0.372706
  constraint.friction+: -0.0246272
  constraint.friction-: -0.424105
  constraint.clearance: -0.0546564
  constraint.clearance_mid: -0.699928
  constraint.swing_descent: -3.43348
  constraint.impact_friction+: -0.934632
  constraint.impact_friction-: -0.175587
  constraint.liftoff: -0.2892
