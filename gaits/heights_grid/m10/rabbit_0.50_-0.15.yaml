format: rcbf-gait-1
model:
  file: models/rabbit.yaml
  load_mass: 10
  load_position: 0.23999999999999999
  rotor_inertia: false
  femur_length: 0.40000000000000002
  tibia_length: 0.40000000000000002
phase:
  theta_plus: -0.13620825399537675
  theta_minus: 0.54840138099538838
bezier:
  degree: 5
  coefficients:
    q31: [-0.098470986425009815, 0.1171842741555022, 0.044821895380695427, 0.33687499984513841, 0.26794662388418028, 0.29831107358868758]
    q32: [0.29831107358868758, 0.19508013820622655, -0.48859604020729169, -0.534620772600507, -0.39899837720049636, -0.098470986425009815]
    q41: [0.12692882234666061, -0.063524094390445346, 1.571852275109606e-17, 0.027843164983576998, 0.44678969216818487, 0.70258397230079594]
    q42: [0.70258397230079594, 1.0695728259239379, 1.8, 1.8, 1.1095803785211376, 0.12692882234666061]
properties:
  dtheta_plus: 1.0197610068243608
  step_length: 0.5
  step_height: -0.14999999999999999
  step_duration: 0.60944369932802489
  speed: 0.8204203284918723
  max_abs_torque: 26.943828655475876
  min_normal_force_mg: 0.19387879195664989
  max_friction_ratio: 0.38211280804094255
  swing_clearance_mid: 0.23502133745957154
  cost_of_transport: 0.20616103689195689
  torque_cost: 141.77606835644903
  zero_dynamics_eigenvalue: 0.30803309789363803
  impact_friction_ratio: 0.22765738769482627
  liftoff_velocity: 0.74943815833513949
provenance:
  command: rcbf gait library --clearance-floor 0.06 --descent-rate 0.1 --speed-min 0.3 --friction 0.5 --torso-max 0.6 --reach-r1 0.5 --step-first 0.3 --step-spacing 0.05 --step-count 8 --max-seconds 60 --height-min -0.2 --height-max 0.2 --height-spacing 0.05 --out gaits/heights_grid --loads 0,5,10,15,20 (load 10 kg) (step 0.5 m, height -0.15 m, degree 5, started from rabbit_0.50_-0.10.yaml)
  rcbf_version: 0.1.0
  git: 1323ce1-dirty
  date: 2026-12-22T11:14:03Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 141.776
  max_constraint_violation: 6.26801e-06
  feasible: true
  evaluations: 631
  seconds: 0.102366
  nlopt_status: 3
  settings.step_length: 0.5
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
  constraint.periodicity: -6.26801e-06
  constraint.eigenvalue: -0.591967
  constraint.phase_velocity: -13.8915
  constraint.torque_q31: -0.997416
  constraint.torque_q32: -0.991886
  constraint.torque_q41: -0.97876
  constraint.torque_q42: -0.967735
  constraint.normal_force: 3.91451e-06
  constraint.friction+: -0.0493038
  constraint.friction-: -0.129167
  constraint.torso: -0.831331
  constraint.reach: -0.4
  constraint.clearance: -4.65454e-08
  constraint.corner_previous_front: -0.0921889
  constraint.corner_current_front: -3.57856
  constraint.clearance_mid: -3.70043
  constraint.swing_descent: -5.23438
  constraint.impact_friction+: -0.709504
  constraint.impact_friction-: -0.265548
  constraint.liftoff: -0.314217
  constraint.speed_min: -1.73475
