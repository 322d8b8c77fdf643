format: rcbf-gait-1
model:
  file: models/rabbit.yaml
  load_mass: 20
  load_position: 0.23999999999999999
  rotor_inertia: false
  femur_length: 0.40000000000000002
  tibia_length: 0.40000000000000002
phase:
  theta_plus: -0.3785316624572217
  theta_minus: 0.26351821269467302
bezier:
  degree: 5
  coefficients:
    q31: [-1.211238381613883, -1.9837772324546119, -0.93506778063547569, -0.47351784049470425, 0.46142557834516851, -0.12077286474024509]
    q32: [-0.12077286474024509, -0.91887537904753636, 1.499999999975365, -0.82291437890545249, -1.4622822132268543, -1.211238381613883]
    q41: [1.2000012, 1.5088646051578174, 2.1261339788400348e-12, 1.5720021019767174, 9.2766791492144465e-12, 0.30316991655651337]
    q42: [0.30316991655651337, 0.68304575200785878, 1.7999999999980618, 1.7999999999416409, 1.7999999999979552, 1.2000012]
properties:
  dtheta_plus: 0.36363467757985207
  step_length: 0.4499999999999999
  step_height: 0.14999999999999999
  step_duration: 465486.90175268013
  speed: 9.6672967231866677e-07
  max_abs_torque: 128.75676280198115
  min_normal_force_mg: 1.1071786093289939
  max_friction_ratio: 0.31781001491585392
  swing_clearance_mid: 0.36556108010886412
  cost_of_transport: 1.0043467983142684
  torque_cost: 4925985027.8686056
  zero_dynamics_eigenvalue: 0.4726155257829201
  impact_friction_ratio: 0.31231597339311401
  liftoff_velocity: 0.048608649245079058
provenance:
  command: rcbf gait library --clearance-floor 0.06 --descent-rate 0.1 --speed-min 0.3 --friction 0.5 --torso-max 0.6 --reach-r1 0.5 --step-first 0.35 --step-spacing 0.05 --step-count 7 --max-seconds 60 --height-min -0.2 --height-max 0.2 --height-spacing 0.05 --out gaits/heights_grid/m20 --fallback gaits/heights_grid/m15 (step 0.45 m, height 0.15 m, degree 5, started from rabbit_0.45_+0.10.yaml)
  rcbf_version: 0.1.0
  git: 62c4aaf-dirty
  date: 2026-12-22T10:59:07Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 21823.9
  max_constraint_violation: 0.20435
  feasible: false
  evaluations: 1827
  seconds: 0.342428
  nlopt_status: 3
  settings.step_length: 0.45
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
  constraint.periodicity: -0.20435
  constraint.eigenvalue: -0.427384
  constraint.phase_velocity: -3.12971
  constraint.torque_q31: -0.642256
  constraint.torque_q32: -0.806745
  constraint.torque_q41: 0.0268335
  constraint.torque_q42: -0.97298
  constraint.normal_force: -0.807851
  constraint.friction+: -0.411119
  constraint.friction-: -0.271601
  constraint.torso: 0.0472396
  constraint.reach: 0.00576964
  constraint.clearance: 0.0436007
  constraint.corner_current_back: -4.17127
  constraint.corner_target_near: -1.76549
  constraint.clearance_mid: -6.31122
  constraint.swing_descent: -21.9353
  constraint.impact_friction+: -0.17915
  constraint.impact_friction-: -0.77538
  constraint.liftoff: -0.106167
  constraint.speed_min: -0.10986
