format: rcbf-gait-1
model:
  file: models/rabbit.yaml
  load_mass: 0
  rotor_inertia: false
  femur_length: 0.40000000000000002
  tibia_length: 0.40000000000000002
phase:
  theta_plus: -0.15044547738748698
  theta_minus: 0.73339369469142324
bezier:
  degree: 5
  coefficients:
    q31: [-0.096710832189034562, 0.12794919425010381, 0.31532261172831688, 0.46158864425904333, 0.59161364523161408, 0.72512935447187543]
    q32: [0.72512935447187543, 0.65320880143436111, 0.12916944493647189, -0.4722082953494488, -0.40735833556154188, -0.096710832189034562]
    q41: [0.15155234157613182, 0.027120575171243416, 0, 0, 0.15051605332981322, 0.27555031241213224]
    q42: [0.27555031241213224, 0.61830669586254616, 1.7999999999999998, 1.8, 1.279855749454317, 0.15155234157613182]
properties:
  dtheta_plus: 1.3986442049062728
  step_length: 0.65000000000000013
  step_height: -0.20000000000000001
  step_duration: 0.57783658720135345
  speed: 1.1248855029207427
  max_abs_torque: 35.612292429883496
  min_normal_force_mg: 0.19804084805174546
  max_friction_ratio: 0.52149645703639536
  swing_clearance_mid: 0.25679794654473653
  cost_of_transport: 0.16824458472834142
  torque_cost: 111.60005545879439
  zero_dynamics_eigenvalue: 0.3009332205442759
  impact_friction_ratio: 0.30438044614288151
  liftoff_velocity: 0.78492244747735529
provenance:
  command: rcbf gait library --clearance-floor 0.06 --descent-rate 0.1 --step-first 0.3 --step-spacing 0.05 --step-count 8 --max-seconds 60 --height-min -0.2 --height-max 0.2 --height-spacing 0.05 --out gaits/heights (step 0.65 m, height -0.2 m, degree 5, started from rabbit_0.65_-0.15.yaml)
  rcbf_version: 0.1.0
  git: 90ac1b8-dirty
  date: 2026-12-22T07:16:01Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 111.6
  max_constraint_violation: 2.78397e-06
  feasible: true
  evaluations: 528
  seconds: 0.0836347
  nlopt_status: 3
  settings.step_length: 0.65
  settings.step_height: -0.2
  settings.stone_width: 0.05
  settings.corner_clearance: 0.02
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
  constraint.periodicity: 1.98125e-07
  constraint.eigenvalue: -0.599067
  constraint.phase_velocity: -31.3815
  constraint.torque_q31: -0.997074
  constraint.torque_q32: -0.996394
  constraint.torque_q41: -0.998217
  constraint.torque_q42: -0.943634
  constraint.normal_force: 2.78397e-06
  constraint.friction+: -0.0170433
  constraint.friction-: -0.173335
  constraint.clearance: -4.2809e-08
  constraint.corner_previous_front: -0.0967062
  constraint.corner_current_front: -3.6861
  constraint.clearance_mid: -4.13596
  constraint.swing_descent: -4.65921
  constraint.impact_friction+: -0.865189
  constraint.impact_friction-: -0.282809
  constraint.liftoff: -0.268952
