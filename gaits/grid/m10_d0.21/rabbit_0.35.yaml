format: rcbf-gait-1
model:
  file: models/rabbit.yaml
  load_mass: 10
  load_position: 0.20999999999999999
  rotor_inertia: false
  femur_length: 0.40000000000000002
  tibia_length: 0.40000000000000002
phase:
  theta_plus: -0.20320756995870254
  theta_minus: 0.24007892226820152
bezier:
  degree: 5
  coefficients:
    q31: [-0.37079720026141555, -0.13934706114014442, -0.043486806022593381, 0.064528771310206484, 0.066122459072712261, 0.1645945172424246]
    q32: [0.1645945172424246, 0.18708669736919864, -0.16825182146375378, -0.78034329548437964, -0.76701746717879626, -0.37079720026141555]
    q41: [0.27193148839924619, 0.023768075066809197, 5.433360623111314e-16, 6.5918147001137451e-16, 3.2387699680851159e-15, 0.087721037845373995]
    q42: [0.087721037845373995, 0.22747400866028758, 1.4154922568904735, 1.7999999999999996, 1.2199969858724551, 0.27193148839924619]
properties:
  dtheta_plus: 0.88490077730844974
  step_length: 0.34999999999999998
  step_duration: 0.82389992240846877
  speed: 0.42480887603055123
  max_abs_torque: 17.491116803068824
  min_normal_force_mg: 0.85213040199896484
  max_friction_ratio: 0.3204481305501698
  swing_clearance_mid: 0.1694704223859444
  cost_of_transport: 0.15833416542281659
  torque_cost: 139.29099929777826
  zero_dynamics_eigenvalue: 0.69914592913629026
  impact_friction_ratio: 0.33273403906651344
  liftoff_velocity: 0.43656058329931013
provenance:
  command: rcbf gait grid --clearance-floor 0.06 --descent-rate 0.1 --out gaits/grid (load 10 kg at 0.21 m) (step 0.35 m, degree 5, started from the neighbouring load's rabbit_0.35.yaml)
  rcbf_version: 0.1.0
  git: ac2c052-dirty
  date: 2026-12-17T05:56:42Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 139.289
  max_constraint_violation: 8.21651e-06
  feasible: true
  evaluations: 569
  seconds: 0.303872
  nlopt_status: 3
  settings.step_length: 0.35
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
  constraint.periodicity: -8.21651e-06
  constraint.eigenvalue: -0.200854
  constraint.phase_velocity: -2.35872
  constraint.torque_q31: -0.990717
  constraint.torque_q32: -0.994497
  constraint.torque_q41: -0.99771
  constraint.torque_q42: -0.986402
  constraint.normal_force: -0.65212
  constraint.friction+: -0.271788
  constraint.friction-: -0.40553
  constraint.clearance: 3.69796e-07
  constraint.clearance_mid: -2.38941
  constraint.swing_descent: -4.37525
  constraint.impact_friction+: -0.885028
  constraint.impact_friction-: -0.253596
  constraint.liftoff: -0.374387
