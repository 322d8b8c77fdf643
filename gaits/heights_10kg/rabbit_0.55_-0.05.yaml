format: rcbf-gait-1
model:
  file: models/rabbit.yaml
  load_mass: 10
  load_position: 0.23999999999999999
  rotor_inertia: false
  femur_length: 0.40000000000000002
  tibia_length: 0.40000000000000002
phase:
  theta_plus: -0.25766127610906697
  theta_minus: 0.44866380917563925
bezier:
  degree: 5
  coefficients:
    q31: [-0.35236732321305986, -0.13795382312236421, 0.003974891466533282, 0.096857000106234714, 0.22579778037309209, 0.41884854836392199]
    q32: [0.41884854836392199, 0.43362211447570842, -0.0262631277324567, -0.83051360730892398, -0.76264393791919372, -0.35236732321305986]
    q41: [0.17474957442654662, 0.018705922413585818, 1.653663297625039e-17, 6.2206099646355825e-19, 1.6009700716897136e-16, 0.0449680018419953]
    q42: [0.0449680018419953, 0.22524065374031815, 1.6634847263160448, 1.8, 1.2195806726222711, 0.17474957442654662]
properties:
  dtheta_plus: 1.1618220986503478
  step_length: 0.55000000000000004
  step_height: -0.050000000000000003
  step_duration: 0.80527701221002268
  speed: 0.68299478522374069
  max_abs_torque: 20.177751792315924
  min_normal_force_mg: 0.65558582591608128
  max_friction_ratio: 0.50001055821485441
  swing_clearance_mid: 0.20916101506413565
  cost_of_transport: 0.14142446111746154
  torque_cost: 113.52115654593571
  zero_dynamics_eigenvalue: 0.49642622327938435
  impact_friction_ratio: 0.38848982077609212
  liftoff_velocity: 0.6045086631695985
provenance:
  command: rcbf gait library --clearance-floor 0.06 --descent-rate 0.1 --friction 0.5 --step-first 0.3 --step-spacing 0.05 --step-count 8 --max-seconds 60 --height-min -0.2 --height-max 0.2 --height-spacing 0.05 --out /tmp/heights_m10f (step 0.55 m, height -0.05 m, degree 5, started from rabbit_0.55.yaml)
  rcbf_version: 0.1.0
  git: 1920049-dirty
  date: 2026-12-22T08:05:39Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 113.52
  max_constraint_violation: 7.09167e-06
  feasible: true
  evaluations: 682
  seconds: 0.132176
  nlopt_status: 3
  settings.step_length: 0.55
  settings.step_height: -0.05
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
  constraint.periodicity: -4.03908e-06
  constraint.eigenvalue: -0.403574
  constraint.phase_velocity: -7.93482
  constraint.torque_q31: -0.993921
  constraint.torque_q32: -0.996187
  constraint.torque_q41: -0.999068
  constraint.torque_q42: -0.981905
  constraint.normal_force: -0.455584
  constraint.friction+: 7.09167e-06
  constraint.friction-: -0.314133
  constraint.clearance: 7.83955e-07
  constraint.corner_previous_front: -0.775239
  constraint.corner_current_front: -2.9974
  constraint.clearance_mid: -3.18322
  constraint.swing_descent: -2.31173
  constraint.impact_friction+: -0.828188
  constraint.impact_friction-: -0.103942
  constraint.liftoff: -0.310663
