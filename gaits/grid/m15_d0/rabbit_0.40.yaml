format: rcbf-gait-1
model:
  file: models/rabbit.yaml
  load_mass: 15
  load_position: 0
  rotor_inertia: false
  femur_length: 0.40000000000000002
  tibia_length: 0.40000000000000002
phase:
  theta_plus: -0.2385289835245058
  theta_minus: 0.26890270277400108
bezier:
  degree: 5
  coefficients:
    q31: [-0.52758577455702538, -0.3301276597314064, -0.16920820718063789, 0.027222526971431498, -0.032253864980465285, 0.08733007082237515]
    q32: [0.08733007082237515, 0.13279168167495362, 0.15644348487493165, -0.81773948397064811, -0.93125488773436804, -0.52758577455702538]
    q41: [0.25364575666628553, 0.066303204590237141, 2.3489729194361367e-17, 1.2035270937447374e-19, 1.1985156466923129e-16, 0.038677438504498174]
    q42: [0.038677438504498174, 0.12132021663838236, 0.38649112321212326, 1.8, 1.2635724836963451, 0.25364575666628553]
properties:
  dtheta_plus: 0.9505650693279023
  step_length: 0.39999999999999991
  step_duration: 0.86904833199050213
  speed: 0.46027359500687876
  max_abs_torque: 19.900010941777381
  min_normal_force_mg: 1.1378454080068212
  max_friction_ratio: 0.33471819065171987
  swing_clearance_mid: 0.09988459732017857
  cost_of_transport: 0.15055017798454076
  torque_cost: 187.67326804252434
  zero_dynamics_eigenvalue: 0.68156270155418996
  impact_friction_ratio: 0.34468607545235685
  liftoff_velocity: 0.43841853416943377
provenance:
  command: rcbf gait grid --clearance-floor 0.06 --descent-rate 0.1 --out gaits/grid (load 15 kg at 0 m) (step 0.4 m, degree 5, started from the neighbouring load's rabbit_0.40.yaml)
  rcbf_version: 0.1.0
  git: ac2c052-dirty
  date: 2026-12-17T05:56:36Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 187.672
  max_constraint_violation: 2.12973e-06
  feasible: true
  evaluations: 556
  seconds: 0.314492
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
  constraint.periodicity: -2.12973e-06
  constraint.eigenvalue: -0.218437
  constraint.phase_velocity: -2.73596
  constraint.torque_q31: -0.982399
  constraint.torque_q32: -0.988091
  constraint.torque_q41: -0.994731
  constraint.torque_q42: -0.993286
  constraint.normal_force: -0.937844
  constraint.friction+: -0.314656
  constraint.friction-: -0.472069
  constraint.clearance: -0.000840515
  constraint.clearance_mid: -0.997692
  constraint.swing_descent: -3.48247
  constraint.impact_friction+: -0.89312
  constraint.impact_friction-: -0.241377
  constraint.liftoff: -0.364506
