format: rcbf-gait-1
model:
  file: models/rabbit.yaml
  load_mass: 15
  load_position: 0.23999999999999999
  rotor_inertia: false
  femur_length: 0.40000000000000002
  tibia_length: 0.40000000000000002
phase:
  theta_plus: -0.25814723567780945
  theta_minus: 0.44800361238752778
bezier:
  degree: 5
  coefficients:
    q31: [-0.33966927967167787, -0.11602788000694642, 0.015287439897693454, 0.070268360472995117, 0.21898440309827574, 0.42732731953648451]
    q32: [0.42732731953648451, 0.44690805865369448, -0.054394470532081171, -0.88326846817146654, -0.77873897126208713, -0.33966927967167787]
    q41: [0.16412792835833145, 0.0016366826660549338, 0, 0, 0, 0.042436426072681208]
    q42: [0.042436426072681208, 0.22630259252748708, 1.7755237393053269, 1.8, 1.230753120476852, 0.16412792835833145]
properties:
  dtheta_plus: 1.1466893715121718
  step_length: 0.55000000000000004
  step_height: -0.050000000000000003
  step_duration: 0.8293879949191838
  speed: 0.66313957203298135
  max_abs_torque: 22.139479731873976
  min_normal_force_mg: 0.70281687084323752
  max_friction_ratio: 0.50001055197241606
  swing_clearance_mid: 0.21663477230797526
  cost_of_transport: 0.15171571616026652
  torque_cost: 124.03201068958072
  zero_dynamics_eigenvalue: 0.49289831648312904
  impact_friction_ratio: 0.37071908765000333
  liftoff_velocity: 0.59705337156276606
provenance:
  command: rcbf gait library --clearance-floor 0.06 --descent-rate 0.1 --speed-min 0.3 --friction 0.5 --torso-max 0.6 --step-first 0.35 --step-spacing 0.05 --step-count 7 --max-seconds 60 --height-min -0.2 --height-max 0.2 --height-spacing 0.05 --out gaits/heights_grid/m15 (step 0.55 m, height -0.05 m, degree 5, started from rabbit_0.55.yaml)
  rcbf_version: 0.1.0
  git: 5f7d850-dirty
  date: 2026-12-22T10:33:31Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 124.032
  max_constraint_violation: 7.37561e-06
  feasible: true
  evaluations: 698
  seconds: 0.114672
  nlopt_status: 3
  settings.step_length: 0.55
  settings.step_height: -0.05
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
  constraint.periodicity: 6.73173e-07
  constraint.eigenvalue: -0.407102
  constraint.phase_velocity: -7.04327
  constraint.torque_q31: -0.993438
  constraint.torque_q32: -0.99587
  constraint.torque_q41: -0.99906
  constraint.torque_q42: -0.978215
  constraint.normal_force: -0.502817
  constraint.friction+: 7.37561e-06
  constraint.friction-: -0.346375
  constraint.torso: -0.896774
  constraint.clearance: 1.16664e-06
  constraint.corner_previous_front: -0.820977
  constraint.corner_current_front: -3.13578
  constraint.clearance_mid: -3.3327
  constraint.swing_descent: -2.25052
  constraint.impact_friction+: -0.816423
  constraint.impact_friction-: -0.121219
  constraint.liftoff: -0.303123
  constraint.speed_min: -1.21046
