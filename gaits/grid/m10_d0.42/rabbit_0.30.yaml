format: rcbf-gait-1
model:
  file: models/rabbit.yaml
  load_mass: 10
  load_position: 0.41999999999999998
  rotor_inertia: false
  femur_length: 0.40000000000000002
  tibia_length: 0.40000000000000002
phase:
  theta_plus: -0.17213961230494693
  theta_minus: 0.20743429290306326
bezier:
  degree: 5
  coefficients:
    q31: [-0.31555836405544285, -0.079694708016464472, 0.0026901205857722127, 0.017502345638968624, 0.078508150624076498, 0.12691201948134817]
    q32: [0.12691201948134817, 0.10604761944777444, -0.35538832938683834, -0.85233703586358822, -0.69229062555505883, -0.31555836405544285]
    q41: [0.27761360441848021, 0.0045322906698608278, 1.8009792585468581e-20, 4.4513696932851623e-20, 4.068219456849358e-20, 0.1518206477609185]
    q42: [0.1518206477609185, 0.36699729791600733, 1.8, 1.8, 1.170770926337503, 0.27761360441848021]
properties:
  dtheta_plus: 0.81115757288852997
  step_length: 0.29999999999999993
  step_duration: 0.76199920068560689
  speed: 0.39370120038193701
  max_abs_torque: 17.873231505413845
  min_normal_force_mg: 0.76233086290982843
  max_friction_ratio: 0.31680052694776034
  swing_clearance_mid: 0.1980584894617963
  cost_of_transport: 0.18025153523157122
  torque_cost: 127.61211692434792
  zero_dynamics_eigenvalue: 0.70519841301868791
  impact_friction_ratio: 0.28941774944798332
  liftoff_velocity: 0.44858476442196726
provenance:
  command: rcbf gait grid --clearance-floor 0.06 --descent-rate 0.1 --out gaits/grid (load 10 kg at 0.42 m) (step 0.3 m, degree 5, started from the neighbouring load's rabbit_0.30.yaml)
  rcbf_version: 0.1.0
  git: ac2c052-dirty
  date: 2026-12-17T05:56:51Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 127.611
  max_constraint_violation: 4.26052e-06
  feasible: true
  evaluations: 573
  seconds: 0.266444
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
  constraint.periodicity: -4.26052e-06
  constraint.eigenvalue: -0.194802
  constraint.phase_velocity: -1.93482
  constraint.torque_q31: -0.994482
  constraint.torque_q32: -0.99727
  constraint.torque_q41: -0.997671
  constraint.torque_q42: -0.985802
  constraint.normal_force: -0.562324
  constraint.friction+: -0.246123
  constraint.friction-: -0.408832
  constraint.clearance: -4.08639e-07
  constraint.clearance_mid: -2.96117
  constraint.swing_descent: -5.53781
  constraint.impact_friction+: -0.854356
  constraint.impact_friction-: -0.298339
  constraint.liftoff: -0.408275
