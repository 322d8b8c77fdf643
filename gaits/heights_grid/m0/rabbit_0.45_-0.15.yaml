format: rcbf-gait-1
model:
  file: models/rabbit.yaml
  load_mass: 0
  rotor_inertia: false
  femur_length: 0.40000000000000002
  tibia_length: 0.40000000000000002
phase:
  theta_plus: -0.11801771273265166
  theta_minus: 0.50628646491604423
bezier:
  degree: 5
  coefficients:
    q31: [-0.047108533494473165, 0.16419637526558448, 0.15170493653216605, 0.35172538768203104, 0.25109343337119944, 0.24468685684022251]
    q32: [0.24468685684022251, 0.16239792246316087, -0.37518014668477589, -0.43284503807598557, -0.2898469886419292, -0.047108533494473165]
    q41: [0.15134381617835951, -0.050676173713776002, 0, 0.14379202599685317, 0.55174880332926568, 0.81636139080635994]
    q42: [0.81636139080635994, 1.1345537000383668, 1.8, 1.8, 1.0177849317688819, 0.15134381617835951]
properties:
  dtheta_plus: 0.94946308125914558
  step_length: 0.45000000000000007
  step_height: -0.14999999999999999
  step_duration: 0.59716805226229253
  speed: 0.75355672209059799
  max_abs_torque: 19.394364544887861
  min_normal_force_mg: 0.19672275991236668
  max_friction_ratio: 0.36717809963478099
  swing_clearance_mid: 0.23446873775644123
  cost_of_transport: 0.19774110632574216
  torque_cost: 132.10005864062666
  zero_dynamics_eigenvalue: 0.29512618890648246
  impact_friction_ratio: 0.23184438855770018
  liftoff_velocity: 0.71869540565111367
provenance:
  command: rcbf gait library --clearance-floor 0.06 --descent-rate 0.1 --speed-min 0.3 --friction 0.5 --torso-max 0.6 --reach-r1 0.5 --step-first 0.3 --step-spacing 0.05 --step-count 8 --max-seconds 60 --height-min -0.2 --height-max 0.2 --height-spacing 0.05 --out gaits/heights_grid --loads 0,5,10,15,20 (load 0 kg) (step 0.45 m, height -0.15 m, degree 5, started from rabbit_0.45_-0.10.yaml)
  rcbf_version: 0.1.0
  git: 1323ce1-dirty
  date: 2026-12-22T11:15:01Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 132.1
  max_constraint_violation: 7.27523e-06
  feasible: true
  evaluations: 630
  seconds: 0.10196
  nlopt_status: 3
  settings.step_length: 0.45
  settings.step_height: -0.15
  settings.stone_width: 0.05
  settings.corner_clearance: 0.02
  settings.speed: free
  settings.reach_R1: 0.5
  settings.speed_min: 0.3
  settings.degree: 5
  settings.torque_limit: 150
  settings.min_normal_fraction: 0.2
  settings.friction: 0.5
  settings.clearance_mid: 0.05
  settings.clearance_floor: 0.06
  settings.max_eigenvalue: 0.9
  settings.samples: 26
  settings.steps: 100
  settings.final_steps: 400
  settings.final_samples: 201
  constraint.periodicity: -7.27523e-06
  constraint.eigenvalue: -0.604874
  constraint.phase_velocity: -12.3161
  constraint.torque_q31: -0.997514
  constraint.torque_q32: -0.993984
  constraint.torque_q41: -0.989817
  constraint.torque_q42: -0.983283
  constraint.normal_force: 2.95281e-06
  constraint.friction+: -0.0416151
  constraint.friction-: -0.125139
  constraint.torso: -0.755412
  constraint.reach: -0.4
  constraint.clearance: -1.3258e-07
  constraint.corner_previous_front: -0.128445
  constraint.corner_current_front: -3.33269
  constraint.clearance_mid: -3.68937
  constraint.swing_descent: -6.14663
  constraint.impact_friction+: -0.712934
  constraint.impact_friction-: -0.261227
  constraint.liftoff: -0.320626
  constraint.speed_min: -1.51187
