format: rcbf-gait-1
model:
  file: models/rabbit.yaml
  load_mass: 5
  load_position: 0.41999999999999998
  rotor_inertia: false
  femur_length: 0.40000000000000002
  tibia_length: 0.40000000000000002
phase:
  theta_plus: -0.3706935454601783
  theta_minus: 0.40342967630798132
bezier:
  degree: 5
  coefficients:
    q31: [-0.88052822539329945, -1.0217924456764631, -0.30354105387601954, 0.049194675389453518, -0.12679503344640211, 0.047290717608560351]
    q32: [0.047290717608560351, -0.07779131713142981, 0.51066185676781617, -0.76727306019175479, -1.2439377225964883, -0.88052822539329945]
    q41: [0.32657963152562397, 0.58114475011031796, 5.4282860813510486e-17, 0, 5.0710962579608504e-17, 0.019188189058223566]
    q42: [0.019188189058223566, 0.19905035110352529, 6.3981542080602282e-16, 1.8, 1.2775860332638307, 0.32657963152562397]
properties:
  dtheta_plus: 0.93272736781413979
  step_length: 0.60000000000000009
  step_duration: 1.0909460112563798
  speed: 0.54998138662151996
  max_abs_torque: 41.486205033951137
  min_normal_force_mg: 0.47084687271929809
  max_friction_ratio: 0.60000000330097436
  swing_clearance_mid: 0.10474142242872891
  cost_of_transport: 0.17566881677690066
  torque_cost: 771.6981797616188
  zero_dynamics_eigenvalue: 0.47095477731499452
  impact_friction_ratio: 0.46845624728064733
  liftoff_velocity: 0.43045919157218848
provenance:
  command: rcbf gait grid --clearance-floor 0.06 --descent-rate 0.1 --out gaits/grid (load 5 kg at 0.42 m) (step 0.6 m, degree 5, started from the neighbouring load's rabbit_0.60.yaml)
  rcbf_version: 0.1.0
  git: ac2c052-dirty
  date: 2026-12-17T05:56:50Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 771.696
  max_constraint_violation: 2.28943e-06
  feasible: true
  evaluations: 750
  seconds: 0.577667
  nlopt_status: 3
  settings.step_length: 0.6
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
  constraint.periodicity: -2.28943e-06
  constraint.eigenvalue: -0.429045
  constraint.phase_velocity: -3.67818
  constraint.torque_q31: -0.923543
  constraint.torque_q32: -0.93151
  constraint.torque_q41: -0.992128
  constraint.torque_q42: -0.997571
  constraint.normal_force: -0.270846
  constraint.friction+: 2.79071e-07
  constraint.friction-: -0.430483
  constraint.clearance: -0.11089
  constraint.clearance_mid: -1.09483
  constraint.swing_descent: -3.26447
  constraint.impact_friction+: -0.967552
  constraint.impact_friction-: -0.119121
  constraint.liftoff: -0.244804
