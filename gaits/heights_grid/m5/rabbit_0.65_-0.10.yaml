format: rcbf-gait-1
model:
  file: models/rabbit.yaml
  load_mass: 5
  load_position: 0.23999999999999999
  rotor_inertia: false
  femur_length: 0.40000000000000002
  tibia_length: 0.40000000000000002
phase:
  theta_plus: -0.26786816394686175
  theta_minus: 0.58092038885876973
bezier:
  degree: 5
  coefficients:
    q31: [-0.39686544140881608, -0.24864962915961925, 0.024891429454467952, 0.16824759508271217, 0.31172758324604705, 0.525804422342533]
    q32: [0.525804422342533, 0.44877714157370335, 0.0018968028768791005, -0.74533952430983952, -0.79101670801920576, -0.39686544140881608]
    q41: [0.16860843635492612, 0.053922204028847898, 0, 3.7000254138222326e-15, 0, 0.020845814463490913]
    q42: [0.020845814463490913, 0.26090444347651459, 1.8, 1.7999999999999994, 1.3128231556489922, 0.16860843635492612]
properties:
  dtheta_plus: 1.1678734992604951
  step_length: 0.65000000000000002
  step_height: -0.10000000000000001
  step_duration: 0.80548029501636298
  speed: 0.80697194459213373
  max_abs_torque: 22.206553731823796
  min_normal_force_mg: 0.38979245969052062
  max_friction_ratio: 0.50001984353265971
  swing_clearance_mid: 0.24270752473293866
  cost_of_transport: 0.15402747477165987
  torque_cost: 143.25969993289209
  zero_dynamics_eigenvalue: 0.37880362912582471
  impact_friction_ratio: 0.40541888347499122
  liftoff_velocity: 0.64591985302928157
provenance:
  command: rcbf gait library --clearance-floor 0.06 --descent-rate 0.1 --speed-min 0.3 --friction 0.5 --torso-max 0.6 --step-first 0.3 --step-spacing 0.05 --step-count 8 --max-seconds 60 --height-min -0.2 --height-max 0.2 --height-spacing 0.05 --out gaits/heights_grid/m5 (step 0.65 m, height -0.1 m, degree 5, started from rabbit_0.65_-0.05.yaml)
  rcbf_version: 0.1.0
  git: 5f7d850-dirty
  date: 2026-12-22T10:32:41Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 143.26
  max_constraint_violation: 7.75639e-06
  feasible: true
  evaluations: 547
  seconds: 0.143799
  nlopt_status: 3
  settings.step_length: 0.65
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
  constraint.periodicity: 3.42488e-07
  constraint.eigenvalue: -0.521196
  constraint.phase_velocity: -12.1824
  constraint.torque_q31: -0.988123
  constraint.torque_q32: -0.992368
  constraint.torque_q41: -0.998563
  constraint.torque_q42: -0.978083
  constraint.normal_force: -0.189793
  constraint.friction+: 7.75639e-06
  constraint.friction-: -0.319823
  constraint.torso: -0.867068
  constraint.clearance: 1.12854e-06
  constraint.corner_previous_front: -0.522872
  constraint.corner_current_front: -3.3638
  constraint.clearance_mid: -3.85415
  constraint.swing_descent: -2.69151
  constraint.impact_friction+: -0.839083
  constraint.impact_friction-: -0.0876516
  constraint.liftoff: -0.275245
  constraint.speed_min: -1.68991
