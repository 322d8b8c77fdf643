format: rcbf-gait-1
model:
  file: models/rabbit.yaml
  load_mass: 10
  load_position: 0.23999999999999999
  rotor_inertia: false
  femur_length: 0.40000000000000002
  tibia_length: 0.40000000000000002
phase:
  theta_plus: -0.4891747928368827
  theta_minus: 0.40390536632661128
bezier:
  degree: 5
  coefficients:
    q31: [-1.3585691347836564, -1.7019785085198937, -1.0262493080988615, 0.40421576647757651, -0.57835143648553666, -0.094029098283682111]
    q32: [-0.094029098283682111, 0.36006025864691138, 0.28808286466551863, -1.4999999999999987, -1.4999999999999998, -1.3585691347836564]
    q41: [0.92021285493239313, 1.3192596852866507, 0, 5.9940286512450563e-17, 1.2433425552427542, 0.17729310025943254]
    q42: [0.17729310025943254, -1.0326979863169847, 1.8, 1.7999999999999923, 1.5717389295686972, 0.92021285493239313]
properties:
  dtheta_plus: 1.1327012209077363
  step_length: 0.65000000000000002
  step_height: 0.10000000000000001
  step_duration: 1.2090480052082564
  speed: 0.53761306184698487
  max_abs_torque: 130.7021935253232
  min_normal_force_mg: 0.2000000671942318
  max_friction_ratio: 0.47793148044069683
  swing_clearance_mid: 0.17087265652600037
  cost_of_transport: 0.56795685393986017
  torque_cost: 5796.0232046175406
  zero_dynamics_eigenvalue: 0.55656960711908743
  impact_friction_ratio: 0.37222560017690759
  liftoff_velocity: 0.075693312959462439
provenance:
  command: rcbf gait library --clearance-floor 0.06 --descent-rate 0.1 --friction 0.5 --torso-max 0.6 --step-first 0.3 --step-spacing 0.05 --step-count 8 --max-seconds 60 --height-min -0.2 --height-max 0.2 --height-spacing 0.05 --out /tmp/heights_t6 (step 0.65 m, height 0.1 m, degree 5, started from rabbit_0.65_+0.05.yaml)
  rcbf_version: 0.1.0
  git: e2a947f-dirty
  date: 2026-12-22T08:28:01Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 5796.02
  max_constraint_violation: 1.94667e-06
  feasible: true
  evaluations: 1538
  seconds: 0.560217
  nlopt_status: 3
  settings.step_length: 0.65
  settings.step_height: 0.1
  settings.stone_width: 0.05
  settings.corner_clearance: 0.02
  settings.speed: free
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
  constraint.periodicity: -1.62608e-06
  constraint.eigenvalue: -0.34343
  constraint.phase_velocity: -3.89254
  constraint.torque_q31: -0.727124
  constraint.torque_q32: -0.799548
  constraint.torque_q41: -0.240749
  constraint.torque_q42: -0.907759
  constraint.normal_force: 1.94667e-06
  constraint.friction+: -0.175813
  constraint.friction-: -0.0241851
  constraint.torso: -1.7337e-09
  constraint.clearance: 1.91754e-08
  constraint.corner_current_back: -3.0958
  constraint.corner_target_near: -2.12294e-07
  constraint.clearance_mid: -2.41745
  constraint.swing_descent: -6.7179
  constraint.impact_friction+: -0.817433
  constraint.impact_friction-: -0.119748
  constraint.liftoff: -0.0577541
