format: rcbf-gait-1
model:
  file: models/rabbit.yaml
  load_mass: 0
  rotor_inertia: false
  femur_length: 0.40000000000000002
  tibia_length: 0.40000000000000002
phase:
  theta_plus: -0.095269972652174684
  theta_minus: 0.49975536668014375
bezier:
  degree: 5
  coefficients:
    q31: [0.0040013312676387969, 0.21760755385203742, 0.15137129487204781, 0.35256235463385921, 0.16583722738058734, 0.11767098502466899]
    q32: [0.11767098502466899, 0.0045959259012953307, -0.49749472039556386, -0.25758697666952624, -0.22747412642268483, 0.0040013312676387969]
    q41: [0.16372422606084192, -0.1585172343298189, 7.8266003144974962e-17, 0.38309120224432952, 0.84319492326226697, 1.1264355972114184]
    q42: [1.1264355972114184, 1.4210086253037311, 1.8, 1.8, 1.0843478367080577, 0.16372422606084192]
properties:
  dtheta_plus: 0.67301561502550444
  step_length: 0.40000000000000013
  step_height: -0.20000000000000001
  step_duration: 0.68520479146007129
  speed: 0.58376707954370632
  max_abs_torque: 28.662464740903665
  min_normal_force_mg: 0.19988998158542409
  max_friction_ratio: 0.24331484575365139
  swing_clearance_mid: 0.24338885226338847
  cost_of_transport: 0.32044492901017979
  torque_cost: 264.7796592205932
  zero_dynamics_eigenvalue: 0.21722896834543901
  impact_friction_ratio: 0.183513439165402
  liftoff_velocity: 0.60731039035119716
provenance:
  command: rcbf gait library --clearance-floor 0.06 --descent-rate 0.1 --step-first 0.3 --step-spacing 0.05 --step-count 8 --max-seconds 60 --height-min -0.2 --height-max 0.2 --height-spacing 0.05 --out gaits/heights (step 0.4 m, height -0.2 m, degree 5, started from rabbit_0.40_-0.15.yaml)
  rcbf_version: 0.1.0
  git: 90ac1b8-dirty
  date: 2026-12-22T07:15:52Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 264.78
  max_constraint_violation: 3.11241e-06
  feasible: true
  evaluations: 750
  seconds: 0.118423
  nlopt_status: 3
  settings.step_length: 0.4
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
  constraint.periodicity: 7.57262e-07
  constraint.eigenvalue: -0.682771
  constraint.phase_velocity: -6.06275
  constraint.torque_q31: -0.994832
  constraint.torque_q32: -0.994991
  constraint.torque_q41: -0.989511
  constraint.torque_q42: -0.963487
  constraint.normal_force: 3.11241e-06
  constraint.friction+: -0.118183
  constraint.friction-: -0.113739
  constraint.clearance: 2.8892e-07
  constraint.corner_previous_front: -0.127272
  constraint.corner_current_front: -3.37551
  constraint.clearance_mid: -3.86778
  constraint.swing_descent: -7.9261
  constraint.impact_friction+: -0.770644
  constraint.impact_friction-: -0.409646
  constraint.liftoff: -0.269227
