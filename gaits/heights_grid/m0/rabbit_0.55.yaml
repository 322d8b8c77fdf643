format: rcbf-gait-1
model:
  file: models/rabbit.yaml
  load_mass: 0
  rotor_inertia: false
  femur_length: 0.40000000000000002
  tibia_length: 0.40000000000000002
phase:
  theta_plus: -0.33112329650278827
  theta_minus: 0.37674310897509072
bezier:
  degree: 5
  coefficients:
    q31: [-0.89634876105057604, -0.94885425281998914, -0.41082634044842048, 0.10120409868139654, -0.1431783037946058, -0.018541666739615492]
    q32: [-0.018541666739615492, -0.10868293185727544, -0.062034038115226786, -0.66280652493948145, -1.2281495974645524, -0.89634876105057604]
    q41: [0.36723195789942031, 0.4778612788987146, 0, 0, 0, 0.027350580233257333]
    q42: [0.027350580233257333, 0.16801023314330701, 0.99081933635538677, 1.7999999573412755, 1.3529555500398591, 0.36723195789942031]
properties:
  dtheta_plus: 0.99131931377487514
  step_length: 0.54999999999999993
  step_duration: 0.98488256525043949
  speed: 0.55844221372742442
  max_abs_torque: 36.587373145157727
  min_normal_force_mg: 0.49633653960790869
  max_friction_ratio: 0.50000106929358268
  swing_clearance_mid: 0.16809931180143128
  cost_of_transport: 0.15410521375998185
  torque_cost: 441.31071096094325
  zero_dynamics_eigenvalue: 0.49285339876188039
  impact_friction_ratio: 0.46162347325281178
  liftoff_velocity: 0.45011972315712256
provenance:
  command: rcbf gait library --clearance-floor 0.06 --descent-rate 0.1 --speed-min 0.3 --friction 0.5 --torso-max 0.6 --reach-r1 0.5 --step-first 0.3 --step-spacing 0.05 --step-count 8 --max-seconds 60 --height-min -0.2 --height-max 0.2 --height-spacing 0.05 --out gaits/heights_grid --loads 0,5,10,15,20 (load 0 kg) (step 0.55 m, degree 5, started from rabbit_0.50.yaml)
  rcbf_version: 0.1.0
  git: 1323ce1-dirty
  date: 2026-12-22T11:14:51Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 441.309
  max_constraint_violation: 2.72336e-06
  feasible: true
  evaluations: 2638
  seconds: 0.414927
  nlopt_status: 3
  settings.step_length: 0.55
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
  constraint.periodicity: -2.72336e-06
  constraint.eigenvalue: -0.407147
  constraint.phase_velocity: -4.59577
  constraint.torque_q31: -0.961415
  constraint.torque_q32: -0.940505
  constraint.torque_q41: -0.990169
  constraint.torque_q42: -0.996212
  constraint.normal_force: -0.296336
  constraint.friction+: 6.68819e-07
  constraint.friction-: -0.273467
  constraint.torso: -0.292522
  constraint.reach: -0.4
  constraint.clearance: -0.100509
  constraint.clearance_mid: -2.36199
  constraint.swing_descent: -3.91138
  constraint.impact_friction+: -0.873087
  constraint.impact_friction-: -0.0348432
  constraint.liftoff: -0.280662
  constraint.speed_min: -0.861493
