format: rcbf-gait-1
model:
  file: models/rabbit.yaml
  load_mass: 0
  rotor_inertia: false
  femur_length: 0.40000000000000002
  tibia_length: 0.40000000000000002
phase:
  theta_plus: -0.26257589861010699
  theta_minus: 0.31189613061484239
bezier:
  degree: 5
  coefficients:
    q31: [-0.62410596263573748, -0.45990635066074126, -0.23614569887537604, -0.037821664330384287, -0.022368054472666175, 0.097367447069185209]
    q32: [0.097367447069185209, 0.087493594122321217, -0.2014324507838309, -0.82920215444403977, -1.0248268264930971, -0.62410596263573748]
    q41: [0.34426419777416245, 0.1746146618833995, 0.00024509261876873187, 0.10734758705550519, 2.7105054312137611e-20, 0.050261436814215826]
    q42: [0.050261436814215826, 0.18104035538119648, 1.39123294609245, 1.7164991831178109, 1.4047775030683021, 0.34426419777416245]
properties:
  dtheta_plus: 0.98947665486232927
  step_length: 0.45000000000000001
  step_duration: 0.86930314894074623
  speed: 0.51765601050488441
  max_abs_torque: 23.358926647914515
  min_normal_force_mg: 0.65557947945857975
  max_friction_ratio: 0.45097310466964757
  swing_clearance_mid: 0.17452398732486901
  cost_of_transport: 0.16855352687028508
  torque_cost: 233.31441996463823
  zero_dynamics_eigenvalue: 0.57220258867916762
  impact_friction_ratio: 0.41109684049102385
  liftoff_velocity: 0.50228103293569315
provenance:
  command: rcbf gait library --clearance-floor 0.06 --descent-rate 0.1 --out gaits/library (step 0.45 m, degree 5, built-in initial guess)
  rcbf_version: 0.1.0
  git: c1e80fb-dirty
  date: 2026-12-13T13:41:11Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 233.312
  max_constraint_violation: 6.38731e-06
  feasible: true
  evaluations: 3985
  seconds: 1.11337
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
  constraint.periodicity: -6.38731e-06
  constraint.eigenvalue: -0.327797
  constraint.phase_velocity: -3.86352
  constraint.torque_q31: -0.985778
  constraint.torque_q32: -0.993378
  constraint.torque_q41: -0.993345
  constraint.torque_q42: -0.975749
  constraint.normal_force: -0.455578
  constraint.friction+: -0.097698
  constraint.friction-: -0.349192
  constraint.clearance: -0.0652174
  constraint.clearance_mid: -2.49048
  constraint.swing_descent: -4.76296
  constraint.impact_friction+: -0.935159
  constraint.impact_friction-: -0.174716
  constraint.liftoff: -0.351232
