format: rcbf-gait-1
model:
  file: models/rabbit.yaml
  load_mass: 20
  load_position: 0.23999999999999999
  rotor_inertia: false
  femur_length: 0.40000000000000002
  tibia_length: 0.40000000000000002
phase:
  theta_plus: -0.11080348297130756
  theta_minus: 0.36053405603602429
bezier:
  degree: 5
  coefficients:
    q31: [-0.082585230044000535, 0.094792891922486855, -0.052781254768013625, 0.20337205337108344, 0.10666598384381692, 0.056470387343808048]
    q32: [0.056470387343808048, -0.10504896585340864, -0.76880978393248423, -0.64341013888738652, -0.33922463171495637, -0.082585230044000535]
    q41: [0.10360672232406838, -0.07933204871807821, 6.4087432614101523e-17, 0, 0.44274159128683338, 0.7681705655631148]
    q42: [0.7681705655631148, 1.2185289357341396, 1.7999999999999987, 1.7999999999999996, 0.88657324745528165, 0.10360672232406838]
properties:
  dtheta_plus: 0.73084766328468997
  step_length: 0.34999999999999987
  step_height: -0.10000000000000001
  step_duration: 0.6082843306854252
  speed: 0.57538881464464797
  max_abs_torque: 21.994608067560396
  min_normal_force_mg: 0.1999332829029635
  max_friction_ratio: 0.25061639661807772
  swing_clearance_mid: 0.21872471389062648
  cost_of_transport: 0.23317446066248537
  torque_cost: 143.30966425148029
  zero_dynamics_eigenvalue: 0.35921513799475963
  impact_friction_ratio: 0.1681655776173695
  liftoff_velocity: 0.72954742911715298
provenance:
  command: rcbf gait library --clearance-floor 0.06 --descent-rate 0.1 --speed-min 0.3 --friction 0.5 --torso-max 0.6 --step-first 0.35 --step-spacing 0.05 --step-count 7 --max-seconds 60 --height-min -0.2 --height-max 0.2 --height-spacing 0.05 --out gaits/heights_grid/m20 (step 0.35 m, height -0.1 m, degree 5, started from rabbit_0.35_-0.05.yaml)
  rcbf_version: 0.1.0
  git: 5f7d850-dirty
  date: 2026-12-22T10:33:42Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 143.308
  max_constraint_violation: 9.50242e-06
  feasible: true
  evaluations: 1020
  seconds: 0.170104
  nlopt_status: 3
  settings.step_length: 0.35
  settings.step_height: -0.1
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
  constraint.periodicity: -9.50242e-06
  constraint.eigenvalue: -0.540785
  constraint.phase_velocity: -5.61345
  constraint.torque_q31: -0.998845
  constraint.torque_q32: -0.992893
  constraint.torque_q41: -0.9785
  constraint.torque_q42: -0.994127
  constraint.normal_force: 4.73064e-06
  constraint.friction+: -0.0654483
  constraint.friction-: -0.134547
  constraint.torso: -0.866631
  constraint.clearance: -4.08147e-07
  constraint.corner_previous_front: -0.211776
  constraint.corner_current_front: -3.17835
  constraint.clearance_mid: -3.37449
  constraint.swing_descent: -6.73322
  constraint.impact_friction+: -0.658914
  constraint.impact_friction-: -0.32724
  constraint.liftoff: -0.443172
  constraint.speed_min: -0.917978
