format: rcbf-gait-1
model:
  file: models/rabbit.yaml
  load_mass: 15
  load_position: 0
  rotor_inertia: false
  femur_length: 0.40000000000000002
  tibia_length: 0.40000000000000002
phase:
  theta_plus: -0.30420639728242244
  theta_minus: 0.33476303923497391
bezier:
  degree: 5
  coefficients:
    q31: [-0.86983294431271618, -0.76329021269494612, -0.39095714672148985, -0.031165027016039362, -0.24983213033210866, -0.1029547016592901]
    q32: [-0.1029547016592901, -0.10683526943418281, 0.2340971167262558, -0.90960919527783424, -1.3419523526850281, -0.86983294431271618]
    q41: [0.2854396212735032, 0.22121128970722198, 9.0124305587857556e-18, 2.0032329202564203e-17, 4.2995392402628285e-17, 0.02962200900144377]
    q42: [0.02962200900144377, 0.13723787271480503, 0, 1.8, 1.4457232790362784, 0.2854396212735032]
properties:
  dtheta_plus: 1.0389291676801022
  step_length: 0.5
  step_duration: 0.98737433531329677
  speed: 0.50639355522781393
  max_abs_torque: 36.345100398369226
  min_normal_force_mg: 0.997885616584957
  max_friction_ratio: 0.4822047097302633
  swing_clearance_mid: 0.089811202223908093
  cost_of_transport: 0.1899199934980941
  torque_cost: 457.54727615057504
  zero_dynamics_eigenvalue: 0.56237254218922283
  impact_friction_ratio: 0.36769307540808316
  liftoff_velocity: 0.50035558244023859
provenance:
  command: rcbf gait grid --clearance-floor 0.06 --descent-rate 0.1 --out gaits/grid (load 15 kg at 0 m) (step 0.5 m, degree 5, started from the neighbouring load's rabbit_0.50.yaml)
  rcbf_version: 0.1.0
  git: ac2c052-dirty
  date: 2026-12-17T05:56:37Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 457.545
  max_constraint_violation: 2.26417e-06
  feasible: true
  evaluations: 497
  seconds: 0.256449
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
  constraint.periodicity: -2.26417e-06
  constraint.eigenvalue: -0.337627
  constraint.phase_velocity: -2.97514
  constraint.torque_q31: -0.94129
  constraint.torque_q32: -0.949392
  constraint.torque_q41: -0.986132
  constraint.torque_q42: -0.989439
  constraint.normal_force: -0.797885
  constraint.friction+: -0.117546
  constraint.friction-: -0.506522
  constraint.clearance: -0.063578
  constraint.clearance_mid: -0.796224
  constraint.swing_descent: -3.93543
  constraint.impact_friction+: -0.908242
  constraint.impact_friction-: -0.218035
  constraint.liftoff: -0.339811
