format: rcbf-gait-1
model:
  file: models/compact.urdf
  load_mass: 9.3000000000000007
  load_position: 0
  rotor_inertia: false
  femur_length: 0.29999999999999999
  tibia_length: 0.35999999999999999
phase:
  theta_plus: -0.20500920237641396
  theta_minus: 0.23441004576543822
bezier:
  degree: 5
  coefficients:
    q31: [-0.37014866712698563, -0.11947686208103631, 0.0027659032675122516, 0.0033720753496686139, 0.07151309079435629, 0.16777583607191413]
    q32: [0.16777583607191413, 0.17644359277102523, -0.1662898813478306, -0.9543328732228431, -0.88563666659675044, -0.37014866712698563]
    q41: [0.23661869306968197, -0.028338604529224154, 3.7810685363349892e-21, 0.021236034223933262, 3.1445836205908486e-20, 0.05611625439201267]
    q42: [0.05611625439201267, 0.20462074494035523, 1.6712912685220886, 1.8, 1.4391009126395744, 0.23661869306968197]
properties:
  dtheta_plus: 0.99241487400921591
  step_length: 0.28666666666666663
  step_duration: 0.71912914003912998
  speed: 0.39863030255048243
  max_abs_torque: 12.853341667157038
  min_normal_force_mg: 0.79014579130052964
  max_friction_ratio: 0.29503796342941324
  swing_clearance_mid: 0.16668716909906359
  cost_of_transport: 0.1302151044521363
  torque_cost: 67.693159385146089
  zero_dynamics_eigenvalue: 0.70900026953356776
  impact_friction_ratio: 0.24134891292090332
  liftoff_velocity: 0.38440407565877693
provenance:
  command: rcbf robot init --model models/compact.urdf --out robots/compact --adaptive (load 9.3 kg at 0 m) (step 0.286667 m, degree 5, started from the neighbouring load's rabbit_0.29.yaml)
  rcbf_version: 0.1.0
  git: 635a951
  date: 2026-12-22T07:45:40Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 67.6925
  max_constraint_violation: 3.53218e-06
  feasible: true
  evaluations: 593
  seconds: 0.199696
  nlopt_status: 3
  settings.step_length: 0.286667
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
  constraint.periodicity: -3.53218e-06
  constraint.eigenvalue: -0.191
  constraint.phase_velocity: -3.2967
  constraint.torque_q31: -0.996038
  constraint.torque_q32: -0.997685
  constraint.torque_q41: -0.998965
  constraint.torque_q42: -0.992657
  constraint.normal_force: -0.590141
  constraint.friction+: -0.320208
  constraint.friction-: -0.377658
  constraint.clearance: -1.57028e-07
  constraint.clearance_mid: -3.06554
  constraint.swing_descent: -3.91285
  constraint.impact_friction+: -0.817866
  constraint.impact_friction-: -0.348641
  constraint.liftoff: -0.297398
