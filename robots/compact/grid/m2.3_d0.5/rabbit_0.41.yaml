format: rcbf-gait-1
model:
  file: models/compact.urdf
  load_mass: 2.3000000000000003
  load_position: 0.5
  rotor_inertia: false
  femur_length: 0.29999999999999999
  tibia_length: 0.35999999999999999
phase:
  theta_plus: -0.31049176513482557
  theta_minus: 0.3255028399386326
bezier:
  degree: 5
  coefficients:
    q31: [-0.60089070265477973, -0.5651124040244766, -0.10662223636601413, -0.050597378239289406, -0.030524379720308886, 0.1288774221341846]
    q32: [0.1288774221341846, 0.075365028684739779, 0.66747166509396183, -0.80868430261909541, -0.98452856863431848, -0.60089070265477973]
    q41: [0.20169895660664675, 0.32925808049471972, 8.501054650813509e-20, 4.4251228194021448e-18, 1.9587683527220063e-20, 0.029837394624745817]
    q42: [0.029837394624745817, 0.28099827244012837, 2.3831526437963644e-18, 1.2853106080585421, 0.98274726637289023, 0.20169895660664675]
properties:
  dtheta_plus: 1.0565118205357369
  step_length: 0.41166666666666663
  step_duration: 0.94388016668170815
  speed: 0.4361429355104644
  max_abs_torque: 22.293288272571044
  min_normal_force_mg: 0.52578649808830835
  max_friction_ratio: 0.55493915256874871
  swing_clearance_mid: 0.051233518663265754
  cost_of_transport: 0.096083784762948099
  torque_cost: 234.05054780950721
  zero_dynamics_eigenvalue: 0.58226410791721117
  impact_friction_ratio: 0.32889458964006119
  liftoff_velocity: 0.37290533637152157
provenance:
  command: rcbf robot init --model models/compact.urdf --out robots/compact --adaptive (load 2.3 kg at 0.5 m) (step 0.411667 m, degree 5, started from the neighbouring load's rabbit_0.41.yaml)
  rcbf_version: 0.1.0
  git: 635a951
  date: 2026-12-22T07:45:52Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 234.048
  max_constraint_violation: 4.60383e-06
  feasible: true
  evaluations: 684
  seconds: 0.212623
  nlopt_status: 3
  settings.step_length: 0.411667
  settings.speed: free
  settings.degree: 5
  settings.torque_limit: 150
  settings.min_normal_fraction: 0.2
  settings.friction: 0.6
  settings.clearance_mid: 0.041
  settings.clearance_floor: 0.049
  settings.max_eigenvalue: 0.9
  settings.samples: 26
  settings.steps: 100
  settings.final_steps: 400
  settings.final_samples: 201
  constraint.periodicity: -4.60383e-06
  constraint.eigenvalue: -0.317736
  constraint.phase_velocity: -2.77363
  constraint.torque_q31: -0.977911
  constraint.torque_q32: -0.98608
  constraint.torque_q41: -0.991532
  constraint.torque_q42: -0.999451
  constraint.normal_force: -0.325784
  constraint.friction+: -0.023691
  constraint.friction-: -0.396912
  constraint.clearance: 1.01193e-06
  constraint.clearance_mid: -0.249598
  constraint.swing_descent: -2.18129
  constraint.impact_friction+: -0.882395
  constraint.impact_friction-: -0.257534
  constraint.liftoff: -0.21604
