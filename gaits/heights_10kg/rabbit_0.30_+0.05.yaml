format: rcbf-gait-1
model:
  file: models/rabbit.yaml
  load_mass: 10
  load_position: 0.23999999999999999
  rotor_inertia: false
  femur_length: 0.40000000000000002
  tibia_length: 0.40000000000000002
phase:
  theta_plus: -0.25012600918776257
  theta_minus: 0.1409843477239075
bezier:
  degree: 5
  coefficients:
    q31: [-0.84543053087690123, -0.78066989959797228, -0.38995501818910627, 0.11227807532801505, -0.23123557246420351, -0.25225487968267368]
    q32: [-0.25225487968267368, -0.46080217743989538, -0.66568810587020533, -1.4954637114600007, -1.4999970000014993, -0.84543053087690123]
    q41: [0.62934000134142754, 0.47064409494716958, 1.0048997715900046e-16, 0, 3.6211717286305407e-16, 0.22520941277631271]
    q42: [0.22520941277631271, 0.57538902639038336, 1.7999999999999998, 1.8, 1.7999999999999992, 0.62934000134142754]
properties:
  dtheta_plus: 0.55884634521022158
  step_length: 0.29999999999999993
  step_height: 0.050000000000000003
  step_duration: 1.0016702693740702
  speed: 0.29949975473212931
  max_abs_torque: 45.403744570054982
  min_normal_force_mg: 0.52955625419760455
  max_friction_ratio: 0.50001737622117537
  swing_clearance_mid: 0.2205829496969271
  cost_of_transport: 0.52291136151036621
  torque_cost: 2080.3900952382432
  zero_dynamics_eigenvalue: 0.56193410082821005
  impact_friction_ratio: 0.039173477600001977
  liftoff_velocity: 0.39992246276634263
provenance:
  command: rcbf gait library --clearance-floor 0.06 --descent-rate 0.1 --friction 0.5 --torso-max 0.6 --step-first 0.3 --step-spacing 0.05 --step-count 8 --max-seconds 60 --height-min -0.2 --height-max 0.2 --height-spacing 0.05 --out /tmp/heights_t6 (step 0.3 m, height 0.05 m, degree 5, started from rabbit_0.30.yaml)
  rcbf_version: 0.1.0
  git: e2a947f-dirty
  date: 2026-12-22T08:27:33Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 2080.39
  max_constraint_violation: 8.69583e-06
  feasible: true
  evaluations: 2943
  seconds: 0.708662
  nlopt_status: 3
  settings.step_length: 0.3
  settings.step_height: 0.05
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
  constraint.periodicity: 9.75832e-07
  constraint.eigenvalue: -0.338066
  constraint.phase_velocity: -1.0073
  constraint.torque_q31: -0.908378
  constraint.torque_q32: -0.928592
  constraint.torque_q41: -0.920802
  constraint.torque_q42: -0.936754
  constraint.normal_force: -0.329557
  constraint.friction+: 8.69583e-06
  constraint.friction-: -0.490848
  constraint.torso: -0.483148
  constraint.clearance: 7.93754e-07
  constraint.corner_current_back: -3.77382
  constraint.corner_target_near: -1.82946
  constraint.clearance_mid: -3.41166
  constraint.swing_descent: -20.6946
  constraint.impact_friction+: -0.53876
  constraint.impact_friction-: -0.460473
  constraint.liftoff: -0.463878
