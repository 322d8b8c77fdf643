format: rcbf-gait-1
model:
  file: models/rabbit.yaml
  load_mass: 20
  load_position: 0.63
  rotor_inertia: false
  femur_length: 0.40000000000000002
  tibia_length: 0.40000000000000002
phase:
  theta_plus: -0.2389998132758884
  theta_minus: 0.26838837891443762
bezier:
  degree: 5
  coefficients:
    q31: [-0.40332506756271158, -0.20128976174708679, 0.026803875092358671, -0.045793873290504362, 0.062572441200648185, 0.2080142389225228]
    q32: [0.2080142389225228, 0.25651598827753741, 0.56116878853444219, -1.0043649117119993, -0.80921865948371019, -0.40332506756271158]
    q41: [0.25017369012966911, 0.099775099824610358, 4.7829852052080584e-16, 0, 2.6520854551222976e-16, 0.042271461539852374]
    q42: [0.042271461539852374, 0.17128076834068004, 0.029108558656332079, 1.8, 1.1179878238762604, 0.25017369012966911]
properties:
  dtheta_plus: 0.92577971957030303
  step_length: 0.40000000000000002
  step_duration: 1.0516590221515276
  speed: 0.38035141768827641
  max_abs_torque: 22.96780079832034
  min_normal_force_mg: 1.0067249934045179
  max_friction_ratio: 0.35561313064603084
  swing_clearance_mid: 0.074443253747200067
  cost_of_transport: 0.19525166475126476
  torque_cost: 342.61253819248935
  zero_dynamics_eigenvalue: 0.66813186277883796
  impact_friction_ratio: 0.31117794160297418
  liftoff_velocity: 0.41967247508488104
provenance:
  command: rcbf gait grid --clearance-floor 0.06 --descent-rate 0.1 --out gaits/grid (load 20 kg at 0.63 m) (step 0.4 m, degree 5, started from the neighbouring load's rabbit_0.40.yaml)
  rcbf_version: 0.1.0
  git: ac2c052-dirty
  date: 2026-12-17T05:57:02Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 342.608
  max_constraint_violation: 7.20749e-06
  feasible: true
  evaluations: 571
  seconds: 0.264136
  nlopt_status: 3
  settings.step_length: 0.4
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
  constraint.periodicity: -7.20749e-06
  constraint.eigenvalue: -0.231868
  constraint.phase_velocity: -0.694007
  constraint.torque_q31: -0.97671
  constraint.torque_q32: -0.980326
  constraint.torque_q41: -0.994891
  constraint.torque_q42: -0.990254
  constraint.normal_force: -0.806718
  constraint.friction+: -0.246026
  constraint.friction-: -0.630462
  constraint.clearance: 7.12636e-08
  constraint.clearance_mid: -0.488865
  constraint.swing_descent: -3.57713
  constraint.impact_friction+: -0.870028
  constraint.impact_friction-: -0.275778
  constraint.liftoff: -0.284531
