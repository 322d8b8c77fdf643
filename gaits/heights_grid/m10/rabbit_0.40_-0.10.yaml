format: rcbf-gait-1
model:
  file: models/rabbit.yaml
  load_mass: 10
  load_position: 0.23999999999999999
  rotor_inertia: false
  femur_length: 0.40000000000000002
  tibia_length: 0.40000000000000002
phase:
  theta_plus: -0.12947926660160802
  theta_minus: 0.40538059165326601
bezier:
  degree: 5
  coefficients:
    q31: [-0.11072055181461092, 0.086220111104984912, 0.038840088692724296, 0.21176209492995596, 0.16380784978374768, 0.14008415442091005]
    q32: [0.14008415442091005, 0.0017459878040763932, -0.53798451042267859, -0.67089227415264607, -0.37401454242900678, -0.11072055181461092]
    q41: [0.1220117113890228, -0.068097251962188646, 8.9658966862459725e-18, 3.3308564799150496e-17, 0.3843975372394402, 0.690122015427729]
    q42: [0.690122015427729, 1.1183970550934192, 1.8, 1.8, 0.92587148782794826, 0.1220117113890228]
properties:
  dtheta_plus: 0.85980152757371209
  step_length: 0.40000000000000008
  step_height: -0.10000000000000001
  step_duration: 0.60583432304832763
  speed: 0.66024651424064651
  max_abs_torque: 11.861405007665283
  min_normal_force_mg: 0.19200840570622221
  max_friction_ratio: 0.29001674421150797
  swing_clearance_mid: 0.22179103026300748
  cost_of_transport: 0.17085472745550156
  torque_cost: 92.815143396765336
  zero_dynamics_eigenvalue: 0.35885298997822768
  impact_friction_ratio: 0.21204051627577308
  liftoff_velocity: 0.74662370540269296
provenance:
  command: rcbf gait library --clearance-floor 0.06 --descent-rate 0.1 --speed-min 0.3 --friction 0.5 --torso-max 0.6 --step-first 0.3 --step-spacing 0.05 --step-count 8 --max-seconds 60 --height-min -0.2 --height-max 0.2 --height-spacing 0.05 --out gaits/heights_grid/m10 (step 0.4 m, height -0.1 m, degree 5, started from rabbit_0.40_-0.05.yaml)
  rcbf_version: 0.1.0
  git: 5f7d850-dirty
  date: 2026-12-22T10:32:55Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 92.8144
  max_constraint_violation: 7.15166e-06
  feasible: true
  evaluations: 697
  seconds: 0.167376
  nlopt_status: 3
  settings.step_length: 0.4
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
  constraint.periodicity: -7.15166e-06
  constraint.eigenvalue: -0.541147
  constraint.phase_velocity: -8.69869
  constraint.torque_q31: -0.998926
  constraint.torque_q32: -0.995757
  constraint.torque_q41: -0.993747
  constraint.torque_q42: -0.995092
  constraint.normal_force: 3.30128e-06
  constraint.friction+: -0.0547988
  constraint.friction-: -0.144716
  constraint.torso: -0.867059
  constraint.clearance: -1.10687e-07
  constraint.corner_previous_front: -0.232473
  constraint.corner_current_front: -3.18993
  constraint.clearance_mid: -3.43582
  constraint.swing_descent: -5.78991
  constraint.impact_friction+: -0.696554
  constraint.impact_friction-: -0.281696
  constraint.liftoff: -0.406964
  constraint.speed_min: -1.20084
