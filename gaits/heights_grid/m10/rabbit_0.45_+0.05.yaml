format: rcbf-gait-1
model:
  file: models/rabbit.yaml
  load_mass: 10
  load_position: 0.23999999999999999
  rotor_inertia: false
  femur_length: 0.40000000000000002
  tibia_length: 0.40000000000000002
phase:
  theta_plus: -0.33327354753463506
  theta_minus: 0.25228129421491569
bezier:
  degree: 5
  coefficients:
    q31: [-0.97104885618155701, -1.0560036222045077, -0.47836830645846923, 0.36692513225923162, -0.178089704323033, -0.14151574900537539]
    q32: [-0.14151574900537539, -0.33349735791866097, -0.31059955210484164, -0.78063205424388349, -1.4999999999999989, -0.97104885618155701]
    q41: [0.58618643944115001, 0.6105051889388442, 3.137918256398281e-16, 0, 4.2374856065469785e-16, 0.098229908587888187]
    q42: [0.098229908587888187, 0.30021123693463614, 1.8, 1.8, 1.8, 0.58618643944115001]
properties:
  dtheta_plus: 0.7318988223519487
  step_length: 0.4499999999999999
  step_height: 0.050000000000000003
  step_duration: 1.2358735530585074
  speed: 0.36411492007928459
  max_abs_torque: 51.128790991208298
  min_normal_force_mg: 0.80467712304498151
  max_friction_ratio: 0.40210533022352613
  swing_clearance_mid: 0.222509081012225
  cost_of_transport: 0.31398927270014515
  torque_cost: 1724.2969544473372
  zero_dynamics_eigenvalue: 0.54300962766383276
  impact_friction_ratio: 0.25219931343900365
  liftoff_velocity: 0.31408091299811497
provenance:
  command: rcbf gait library --clearance-floor 0.06 --descent-rate 0.1 --speed-min 0.3 --friction 0.5 --torso-max 0.6 --step-first 0.3 --step-spacing 0.05 --step-count 8 --max-seconds 60 --height-min -0.2 --height-max 0.2 --height-spacing 0.05 --out gaits/heights_grid/m10 (step 0.45 m, height 0.05 m, degree 5, started from rabbit_0.45.yaml)
  rcbf_version: 0.1.0
  git: 5f7d850-dirty
  date: 2026-12-22T10:32:55Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 1724.29
  max_constraint_violation: 4.29819e-06
  feasible: true
  evaluations: 546
  seconds: 0.125127
  nlopt_status: 3
  settings.step_length: 0.45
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
  constraint.periodicity: -4.29819e-06
  constraint.eigenvalue: -0.35699
  constraint.phase_velocity: -0.944006
  constraint.torque_q31: -0.884719
  constraint.torque_q32: -0.939489
  constraint.torque_q41: -0.915013
  constraint.torque_q42: -0.977474
  constraint.normal_force: -0.604675
  constraint.friction+: -0.0787727
  constraint.friction-: -0.382739
  constraint.torso: -0.321495
  constraint.clearance: -1.54038e-07
  constraint.corner_current_back: -4.31893
  constraint.corner_target_near: -0.0450828
  constraint.clearance_mid: -3.45018
  constraint.swing_descent: -11.4774
  constraint.impact_friction+: -0.729362
  constraint.impact_friction-: -0.240277
  constraint.liftoff: -0.282936
  constraint.speed_min: -0.213759
