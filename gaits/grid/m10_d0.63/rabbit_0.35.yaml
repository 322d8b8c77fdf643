format: rcbf-gait-1
model:
  file: models/rabbit.yaml
  load_mass: 10
  load_position: 0.63
  rotor_inertia: false
  femur_length: 0.40000000000000002
  tibia_length: 0.40000000000000002
phase:
  theta_plus: -0.20243358013344501
  theta_minus: 0.24094526945355932
bezier:
  degree: 5
  coefficients:
    q31: [-0.35941675003524509, -0.12963636921851115, -0.0031077601621564521, 0.0037870727956048431, 0.084165875343909249, 0.1782122112895102]
    q32: [0.1782122112895102, 0.1988659192851211, -0.084860605618800461, -0.89503670794961465, -0.74374461227793676, -0.35941675003524509]
    q41: [0.27781649113461976, 0.042656847440273205, 9.2287107730279451e-18, 1.0911200098583441e-20, 0, 0.089316267659117821]
    q42: [0.089316267659117821, 0.24357819802141703, 1.3209964585190948, 1.8, 1.1767227347430758, 0.27781649113461976]
properties:
  dtheta_plus: 0.90375313359546805
  step_length: 0.35000000000000003
  step_duration: 0.84808970150497465
  speed: 0.41269219444465455
  max_abs_torque: 17.308437278157278
  min_normal_force_mg: 0.88190198407185971
  max_friction_ratio: 0.32590408797403597
  swing_clearance_mid: 0.15886983633605944
  cost_of_transport: 0.17117755793269729
  torque_cost: 161.61117744719243
  zero_dynamics_eigenvalue: 0.69452647609266094
  impact_friction_ratio: 0.31801517330800272
  liftoff_velocity: 0.44558705884363986
provenance:
  command: rcbf gait grid --clearance-floor 0.06 --descent-rate 0.1 --out gaits/grid (load 10 kg at 0.63 m) (step 0.35 m, degree 5, started from the neighbouring load's rabbit_0.35.yaml)
  rcbf_version: 0.1.0
  git: ac2c052-dirty
  date: 2026-12-17T05:56:59Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 161.61
  max_constraint_violation: 5.36886e-06
  feasible: true
  evaluations: 538
  seconds: 0.254538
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
  constraint.periodicity: -5.36886e-06
  constraint.eigenvalue: -0.205474
  constraint.phase_velocity: -1.8209
  constraint.torque_q31: -0.991368
  constraint.torque_q32: -0.995162
  constraint.torque_q41: -0.997418
  constraint.torque_q42: -0.986685
  constraint.normal_force: -0.681896
  constraint.friction+: -0.257639
  constraint.friction-: -0.423472
  constraint.clearance: -4.2035e-07
  constraint.clearance_mid: -2.1774
  constraint.swing_descent: -4.51286
  constraint.impact_friction+: -0.874842
  constraint.impact_friction-: -0.268724
  constraint.liftoff: -0.353643
