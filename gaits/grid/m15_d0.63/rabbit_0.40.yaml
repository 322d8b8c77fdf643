format: rcbf-gait-1
model:
  file: models/rabbit.yaml
  load_mass: 15
  load_position: 0.63
  rotor_inertia: false
  femur_length: 0.40000000000000002
  tibia_length: 0.40000000000000002
phase:
  theta_plus: -0.23804239614619602
  theta_minus: 0.26949838567076256
bezier:
  degree: 5
  coefficients:
    q31: [-0.41052565694591098, -0.20929680216143434, 0.0047951936115672965, -0.029515460982261942, 0.064160235595841622, 0.20361350548880452]
    q32: [0.20361350548880452, 0.25052554111701525, 0.48419015032899815, -0.96262535153091422, -0.80371032540596121, -0.41052565694591098]
    q41: [0.25923862685205906, 0.1053563835053998, 1.7130219581602395e-20, 2.0223886103055964e-20, 6.1617655509942946e-21, 0.046041865616545274]
    q42: [0.046041865616545274, 0.17153901420179757, 0.091415473425110041, 1.8, 1.1231994350286942, 0.25923862685205906]
properties:
  dtheta_plus: 0.93497584664368449
  step_length: 0.39999999999999997
  step_duration: 0.99109517014469217
  speed: 0.40359393532470056
  max_abs_torque: 20.346967156700323
  min_normal_force_mg: 0.9402121554176871
  max_friction_ratio: 0.36358276675378737
  swing_clearance_mid: 0.077919133479669778
  cost_of_transport: 0.17730326989174736
  torque_cost: 278.85901415069696
  zero_dynamics_eigenvalue: 0.66845445002339721
  impact_friction_ratio: 0.32604415580610768
  liftoff_velocity: 0.42677636453462908
provenance:
  command: rcbf gait grid --clearance-floor 0.06 --descent-rate 0.1 --out gaits/grid (load 15 kg at 0.63 m) (step 0.4 m, degree 5, started from the neighbouring load's rabbit_0.40.yaml)
  rcbf_version: 0.1.0
  git: ac2c052-dirty
  date: 2026-12-17T05:57:00Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 278.856
  max_constraint_violation: 6.45987e-06
  feasible: true
  evaluations: 568
  seconds: 0.237509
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
  constraint.periodicity: -6.45987e-06
  constraint.eigenvalue: -0.231546
  constraint.phase_velocity: -1.1513
  constraint.torque_q31: -0.9816
  constraint.torque_q32: -0.987142
  constraint.torque_q41: -0.994827
  constraint.torque_q42: -0.991418
  constraint.normal_force: -0.740207
  constraint.friction+: -0.222279
  constraint.friction-: -0.549486
  constraint.clearance: -4.48822e-07
  constraint.clearance_mid: -0.558383
  constraint.swing_descent: -3.60773
  constraint.impact_friction+: -0.880429
  constraint.impact_friction-: -0.260461
  constraint.liftoff: -0.298985
