format: rcbf-gait-1
model:
  file: models/rabbit.yaml
  load_mass: 10
  load_position: 0.23999999999999999
  rotor_inertia: false
  femur_length: 0.40000000000000002
  tibia_length: 0.40000000000000002
phase:
  theta_plus: -0.42596678478587491
  theta_minus: 0.36200713272722906
bezier:
  degree: 5
  coefficients:
    q31: [-1.1965076944537729, -1.6581692429456376, -0.60444694887310746, 0.50356293213311132, -0.16640890867143898, -0.13667177299209554]
    q32: [-0.13667177299209554, -0.41127909192353679, -0.17688787282195845, -0.33773284300061385, -1.5, -1.1965076944537729]
    q41: [0.58066424769464386, 1.0904288763033647, 2.7234756232185926e-19, 5.0775707660514254e-17, 0, 0.036940239797496881]
    q42: [0.036940239797496881, 0.18587848482401523, 1.8, 0.81240802171932247, 1.3906674415996396, 0.58066424769464386]
properties:
  dtheta_plus: 0.81514565967965824
  step_length: 0.59999999999999998
  step_height: 0.050000000000000003
  step_duration: 1.3372862153373122
  speed: 0.44866984578066421
  max_abs_torque: 68.872928220987262
  min_normal_force_mg: 0.7058841159593664
  max_friction_ratio: 0.49999996504083288
  swing_clearance_mid: 0.13533622189894118
  cost_of_transport: 0.32817509255934751
  torque_cost: 2549.1541527519671
  zero_dynamics_eigenvalue: 0.44519819431259616
  impact_friction_ratio: 0.3233434409403611
  liftoff_velocity: 0.22919501378093893
provenance:
  command: rcbf gait library --clearance-floor 0.06 --descent-rate 0.1 --speed-min 0.3 --friction 0.5 --torso-max 0.6 --step-first 0.3 --step-spacing 0.05 --step-count 8 --max-seconds 60 --height-min -0.2 --height-max 0.2 --height-spacing 0.05 --out gaits/heights_grid/m10 (step 0.6 m, height 0.05 m, degree 5, started from rabbit_0.60.yaml)
  rcbf_version: 0.1.0
  git: 5f7d850-dirty
  date: 2026-12-22T10:33:06Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 2549.15
  max_constraint_violation: 2.82621e-06
  feasible: true
  evaluations: 4862
  seconds: 1.17295
  nlopt_status: 3
  settings.step_length: 0.6
  settings.step_height: 0.05
  settings.stone_width: 0.05
  settings.corner_clearance: 0.02
  settings.speed: free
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
  constraint.periodicity: -2.82621e-06
  constraint.eigenvalue: -0.454802
  constraint.phase_velocity: -1.57415
  constraint.torque_q31: -0.789176
  constraint.torque_q32: -0.957131
  constraint.torque_q41: -0.928975
  constraint.torque_q42: -0.992217
  constraint.normal_force: -0.505883
  constraint.friction+: 2.64822e-07
  constraint.friction-: -0.293106
  constraint.torso: 7.34981e-10
  constraint.clearance: -4.42705e-10
  constraint.corner_current_back: -2.03795
  constraint.corner_target_near: -6.26613e-11
  constraint.clearance_mid: -1.70672
  constraint.swing_descent: -7.36681
  constraint.impact_friction+: -0.783408
  constraint.impact_friction-: -0.168088
  constraint.liftoff: -0.167954
  constraint.speed_min: -0.495605
