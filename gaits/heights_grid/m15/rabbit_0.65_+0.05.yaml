format: rcbf-gait-1
model:
  file: models/rabbit.yaml
  load_mass: 15
  load_position: 0.23999999999999999
  rotor_inertia: false
  femur_length: 0.40000000000000002
  tibia_length: 0.40000000000000002
phase:
  theta_plus: -0.50376142523879464
  theta_minus: 0.34360910942006573
bezier:
  degree: 5
  coefficients:
    q31: [-1.1374217607198673, -1.1576426425864108, -0.47796361905492007, -0.42005288907591326, -0.94297472621980549, -0.31226937541056687]
    q32: [-0.31226937541056687, 0.26487793483293043, -0.09657957196627058, -1.4964573231452873, -1.4999999999999933, -1.1374217607198673]
    q41: [0.24446942312855868, 0.78524825691261191, 3.075178525995155e-16, 1.1074828730407889e-15, 0.82432296372115876, 0.28890572182767854]
    q42: [0.28890572182767854, -0.42432454168637607, 1.8, 1.1941979316329523, 0.28505513622873924, 0.24446942312855868]
properties:
  dtheta_plus: 1.6986174397722715
  step_length: 0.65000000000000002
  step_height: 0.050000000000000003
  step_duration: 0.91661588450958476
  speed: 0.70913019399371224
  max_abs_torque: 126.84980627677024
  min_normal_force_mg: 0.92794635818254201
  max_friction_ratio: 0.49998840669529071
  swing_clearance_mid: 0.085535521970097839
  cost_of_transport: 0.39799640084266119
  torque_cost: 2832.0941678826971
  zero_dynamics_eigenvalue: 0.80681206695631447
  impact_friction_ratio: 0.42548539418833314
  liftoff_velocity: 0.40580725518547578
provenance:
  command: rcbf gait library --clearance-floor 0.06 --descent-rate 0.1 --speed-min 0.3 --friction 0.5 --torso-max 0.6 --reach-r1 0.5 --step-first 0.35 --step-spacing 0.05 --step-count 7 --max-seconds 60 --height-min -0.2 --height-max 0.2 --height-spacing 0.05 --out gaits/heights_grid/m15 --fallback gaits/heights_grid/m10 (step 0.65 m, height 0.05 m, degree 5, started from rabbit_0.65.yaml)
  rcbf_version: 0.1.0
  git: 62c4aaf-dirty
  date: 2026-12-22T10:58:35Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 2832.08
  max_constraint_violation: 3.98428e-06
  feasible: true
  evaluations: 646
  seconds: 0.136788
  nlopt_status: 3
  settings.step_length: 0.65
  settings.step_height: 0.05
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
  constraint.periodicity: -3.98428e-06
  constraint.eigenvalue: -0.0931879
  constraint.phase_velocity: -6.6267
  constraint.torque_q31: -0.284832
  constraint.torque_q32: -0.879176
  constraint.torque_q41: -0.896998
  constraint.torque_q42: -0.921315
  constraint.normal_force: -0.72794
  constraint.friction+: -0.148313
  constraint.friction-: -7.38122e-06
  constraint.torso: -0.0502961
  constraint.reach: -0.4
  constraint.clearance: -4.69038e-07
  constraint.corner_current_back: -1.09705
  constraint.corner_target_near: -7.15259e-06
  constraint.clearance_mid: -0.71071
  constraint.swing_descent: -3.42107
  constraint.impact_friction+: -0.851604
  constraint.impact_friction-: -0.0685661
  constraint.liftoff: -0.170339
  constraint.speed_min: -1.36385
