format: rcbf-gait-1
model:
  file: models/rabbit.yaml
  load_mass: 0
  rotor_inertia: false
  femur_length: 0.40000000000000002
  tibia_length: 0.40000000000000002
phase:
  theta_plus: 0.046624427967326548
  theta_minus: 0.51425871274692536
bezier:
  degree: 5
  coefficients:
    q31: [0.11863283565274504, 0.73809365142404926, 0.066577551310585473, 0.20107200132625855, 0.032864777453527796, 0.12075077430699765]
    q32: [0.12075077430699765, 0.50980143483443285, -0.66145495780676111, -0.44321146387220189, -0.22354286892067038, 0.11863283565274504]
    q41: [0.1523279185280795, 0.03731948809115504, 1.6068942928353124e-17, 0.3209649252373647, 0.77187268981381685, 1.0833606107787719]
    q42: [1.0833606107787719, 1.4011090823940271, 1.8, 1.8, 0.88802162709864729, 0.1523279185280795]
properties:
  dtheta_plus: 0.63920781869517063
  step_length: 0.29999999999999993
  step_height: -0.20000000000000001
  step_duration: 383460.27174959477
  speed: 7.8234962550671843e-07
  max_abs_torque: 5267926.2511494942
  min_normal_force_mg: -1392.3792867029929
  max_friction_ratio: 60.993229052374573
  swing_clearance_mid: 0.22909166920682159
  cost_of_transport: 337.75635885393837
  torque_cost: 8346950328.3542194
  zero_dynamics_eigenvalue: -4.993986039781853
  impact_friction_ratio: 0.040507852630946792
  liftoff_velocity: 0.57325740583311813
provenance:
  command: rcbf gait library --clearance-floor 0.06 --descent-rate 0.1 --step-first 0.3 --step-spacing 0.05 --step-count 8 --max-seconds 60 --height-min -0.2 --height-max 0.2 --height-spacing 0.05 --out gaits/heights (step 0.3 m, height -0.2 m, degree 5, started from rabbit_0.30_-0.15.yaml)
  rcbf_version: 0.1.0
  git: 90ac1b8-dirty
  date: 2026-12-22T07:15:47Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 6.52546e+09
  max_constraint_violation: 425.847
  feasible: false
  evaluations: 7930
  seconds: 1.53705
  nlopt_status: 3
  settings.step_length: 0.3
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
  constraint.periodicity: 1.08566
  constraint.eigenvalue: -5.89399
  constraint.phase_velocity: 425.847
  constraint.torque_q31: 15.4815
  constraint.torque_q32: 0.116213
  constraint.torque_q41: 19.7995
  constraint.torque_q42: -0.109741
  constraint.normal_force: 6.40364
  constraint.friction+: 3.47611
  constraint.friction-: 3.96825
  constraint.clearance: -0.0180068
  constraint.corner_previous_front: -0.0567425
  constraint.corner_current_front: -3.41606
  constraint.clearance_mid: -3.58183
  constraint.swing_descent: -11.4421
  constraint.impact_friction+: -0.639983
  constraint.impact_friction-: -0.559034
  constraint.liftoff: -0.331815
