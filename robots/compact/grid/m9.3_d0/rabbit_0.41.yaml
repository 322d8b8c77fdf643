format: rcbf-gait-1
model:
  file: models/compact.urdf
  load_mass: 9.3000000000000007
  load_position: 0
  rotor_inertia: false
  femur_length: 0.29999999999999999
  tibia_length: 0.35999999999999999
phase:
  theta_plus: -0.31260989891969576
  theta_minus: 0.32326906557967622
bezier:
  degree: 5
  coefficients:
    q31: [-0.69965150374207874, -0.60998432698166205, -0.19290999871327305, -0.14519154691783281, -0.23603694857785393, -0.0031530898631011439]
    q32: [-0.0031530898631011439, 0.084876681957303232, 0.63190965162527313, -0.90607225904857946, -1.1413213633569306, -0.69965150374207874]
    q41: [0.18270674776120355, 0.24179165782911916, 0, 1.3307124629969585e-16, 0.16483008711709249, 0.07161070374692062]
    q42: [0.07161070374692062, 0.087794739368756217, 8.6596396818931144e-17, 1.2634626889976557, 1.078710191565698, 0.18270674776120355]
properties:
  dtheta_plus: 1.1631167839776162
  step_length: 0.41166666666666663
  step_duration: 0.92595513458354251
  speed: 0.44458597537970107
  max_abs_torque: 27.856967303678196
  min_normal_force_mg: 0.77837915775531563
  max_friction_ratio: 0.45630471240388509
  swing_clearance_mid: 0.050842758981605285
  cost_of_transport: 0.11517628758905329
  torque_cost: 275.16085131452371
  zero_dynamics_eigenvalue: 0.59719395600480996
  impact_friction_ratio: 0.32499798235350247
  liftoff_velocity: 0.41708897057357941
provenance:
  command: rcbf robot init --model models/compact.urdf --out robots/compact --adaptive (load 9.3 kg at 0 m) (step 0.411667 m, degree 5, started from the neighbouring load's rabbit_0.41.yaml)
  rcbf_version: 0.1.0
  git: 635a951
  date: 2026-12-22T07:45:39Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 275.159
  max_constraint_violation: 3.07266e-06
  feasible: true
  evaluations: 500
  seconds: 0.165459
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
  constraint.periodicity: -3.07266e-06
  constraint.eigenvalue: -0.302806
  constraint.phase_velocity: -2.87916
  constraint.torque_q31: -0.96551
  constraint.torque_q32: -0.982414
  constraint.torque_q41: -0.996614
  constraint.torque_q42: -0.998828
  constraint.normal_force: -0.578378
  constraint.friction+: -0.111849
  constraint.friction-: -0.439737
  constraint.clearance: 4.1676e-07
  constraint.clearance_mid: -0.240067
  constraint.swing_descent: -1.91467
  constraint.impact_friction+: -0.879705
  constraint.impact_friction-: -0.261536
  constraint.liftoff: -0.242818
