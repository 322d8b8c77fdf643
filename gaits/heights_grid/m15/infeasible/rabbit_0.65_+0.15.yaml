format: rcbf-gait-1
model:
  file: models/rabbit.yaml
  load_mass: 15
  load_position: 0.23999999999999999
  rotor_inertia: false
  femur_length: 0.40000000000000002
  tibia_length: 0.40000000000000002
phase:
  theta_plus: -0.56814147849900365
  theta_minus: 0.33681587995749052
bezier:
  degree: 5
  coefficients:
    q31: [-1.47732481170241, -2.1027796562118906, -0.63275930875788222, 0.5544154973979708, -0.34287834756906466, -0.1537763453810459]
    q32: [-0.1537763453810459, -0.0028598339753356794, 1.2323892637171137, -1.2595511289334205, -1.5, -1.47732481170241]
    q41: [0.91870014219439633, 1.6060489414368382, 5.4158710502405505e-10, 1.4529203447993799e-09, 0.6531235063512536, 0.081517926464656609]
    q42: [0.081517926464656609, -0.70163032768488742, 1.8, 0.93270847101944865, 0.8285186369918327, 0.91870014219439633]
properties:
  dtheta_plus: 0.57964595038632793
  step_length: 0.65000000000000013
  step_height: 0.14999999999999999
  step_duration: 737540.72756404232
  speed: 8.8130726305356363e-07
  max_abs_torque: 78.029144815212447
  min_normal_force_mg: 0.97193351168275033
  max_friction_ratio: 0.4416724071747663
  swing_clearance_mid: 0.09442457725923703
  cost_of_transport: 0.66582343346298067
  torque_cost: 3007078700.7620997
  zero_dynamics_eigenvalue: 0.41382276069599183
  impact_friction_ratio: 0.033843525797204344
  liftoff_velocity: 0.043913132356065393
provenance:
  command: rcbf gait library --clearance-floor 0.06 --descent-rate 0.1 --speed-min 0.3 --friction 0.5 --torso-max 0.6 --reach-r1 0.5 --step-first 0.35 --step-spacing 0.05 --step-count 7 --max-seconds 60 --height-min -0.2 --height-max 0.2 --height-spacing 0.05 --out gaits/heights_grid/m15 --fallback gaits/heights_grid/m10 (step 0.65 m, height 0.15 m, degree 5, started from rabbit_0.65_+0.10.yaml)
  rcbf_version: 0.1.0
  git: 62c4aaf-dirty
  date: 2026-12-22T10:58:35Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 7.62493e+07
  max_constraint_violation: 1.40352
  feasible: false
  evaluations: 1714
  seconds: 0.346368
  nlopt_status: "stopped: nlopt roundoff-limited"
  settings.step_length: 0.65
  settings.step_height: 0.15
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
  constraint.periodicity: -0.399874
  constraint.eigenvalue: -0.486177
  constraint.phase_velocity: 1.40352
  constraint.torque_q31: 0.0020092
  constraint.torque_q32: -0.609133
  constraint.torque_q41: -0.136441
  constraint.torque_q42: -0.917736
  constraint.normal_force: -0.452437
  constraint.friction+: -0.113012
  constraint.friction-: 0.143129
  constraint.torso: 0.000188278
  constraint.reach: -2.30913e-10
  constraint.clearance: 0.100792
  constraint.corner_current_back: -1.2401
  constraint.corner_target_near: -1.42753
  constraint.clearance_mid: -0.888492
  constraint.swing_descent: -7.77539
  constraint.impact_friction+: -0.46589
  constraint.impact_friction-: -0.533538
  constraint.liftoff: -0.0533887
  constraint.speed_min: 0.99997
