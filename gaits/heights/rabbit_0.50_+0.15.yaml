format: rcbf-gait-1
model:
  file: models/rabbit.yaml
  load_mass: 0
  rotor_inertia: false
  femur_length: 0.40000000000000002
  tibia_length: 0.40000000000000002
phase:
  theta_plus: -0.41928190711349689
  theta_minus: 0.29768781577568615
bezier:
  degree: 5
  coefficients:
    q31: [-1.614041385979462, -3.6413658514727834, -0.47069797406913566, -1.0847480975075658, 1.0834993982417884, -0.47144274996460367]
    q32: [-0.47144274996460367, -2.6020951848279399, 0.85391699993345882, -0.94436130545207919, -1.4999999038152396, -1.614041385979462]
    q41: [1.1990069652982651, 1.4361413213711791, 0.0019697693005461241, 0.8967603498167781, 7.2395771614308998e-06, 0.34774913904691457]
    q42: [0.34774913904691457, 0.76991559138938781, 1.7999998818308773, 0.89243312525871399, 1.8, 1.1990069652982651]
properties:
  dtheta_plus: 0.34322866949191377
  step_length: 0.50000000000000022
  step_height: 0.14999999999999999
  step_duration: 1.3292063095445277
  speed: 0.37616432935180144
  max_abs_torque: 72.094601130462877
  min_normal_force_mg: 0.51382370816089296
  max_friction_ratio: 0.30888297261557657
  swing_clearance_mid: 0.21507081933918787
  cost_of_transport: 1.228961967145022
  torque_cost: 8896.3949108960078
  zero_dynamics_eigenvalue: 0.37820390236598284
  impact_friction_ratio: 0.43287582015687154
  liftoff_velocity: 0.11547573760363783
provenance:
  command: rcbf gait library --clearance-floor 0.06 --descent-rate 0.1 --step-first 0.3 --step-spacing 0.05 --step-count 8 --max-seconds 60 --height-min -0.2 --height-max 0.2 --height-spacing 0.05 --out gaits/heights (step 0.5 m, height 0.15 m, degree 5, started from rabbit_0.50_+0.10.yaml)
  rcbf_version: 0.1.0
  git: 90ac1b8-dirty
  date: 2026-12-22T07:15:54Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 8895.17
  max_constraint_violation: 4.64135e-06
  feasible: true
  evaluations: 1240
  seconds: 0.196243
  nlopt_status: 3
  settings.step_length: 0.5
  settings.step_height: 0.15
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
  constraint.periodicity: 4.64135e-06
  constraint.eigenvalue: -0.521796
  constraint.phase_velocity: -1.94513
  constraint.torque_q31: -0.768995
  constraint.torque_q32: -0.950476
  constraint.torque_q41: -0.819652
  constraint.torque_q42: -0.987654
  constraint.normal_force: -0.313825
  constraint.friction+: -0.419966
  constraint.friction-: -0.149584
  constraint.clearance: -0.00202071
  constraint.corner_current_back: -2.79495
  constraint.corner_target_near: -2.31024
  constraint.clearance_mid: -3.30142
  constraint.swing_descent: -32.3685
  constraint.impact_friction+: -0.153371
  constraint.impact_friction-: -0.947879
  constraint.liftoff: -0.259603
