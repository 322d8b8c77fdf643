format: rcbf-gait-1
model:
  file: models/rabbit.yaml
  load_mass: 20
  load_position: 0.23999999999999999
  rotor_inertia: false
  femur_length: 0.40000000000000002
  tibia_length: 0.40000000000000002
phase:
  theta_plus: -0.2800061598843181
  theta_minus: 0.17527385803002044
bezier:
  degree: 5
  coefficients:
    q31: [-0.85444198661009674, -0.887215345602273, -0.33533199796711877, 0.19854409517973823, -0.18151597326265859, -0.19274834099153831]
    q32: [-0.19274834099153831, -0.44428236763647988, -0.17286092438043474, -1.3883520441482529, -1.4999970000014999, -0.85444198661009674]
    q41: [0.60270741112996773, 0.52640637066758511, 8.8353907466422562e-17, 0, 0, 0.18988015572152797]
    q42: [0.18988015572152797, 0.51842745104068377, 1.8, 1.7999999999999965, 1.7999999999999998, 0.60270741112996773]
properties:
  dtheta_plus: 0.55006826813477483
  step_length: 0.34999999999999987
  step_height: 0.050000000000000003
  step_duration: 1.166664256323553
  speed: 0.30000061980379533
  max_abs_torque: 60.636110388087523
  min_normal_force_mg: 1.0103349901461538
  max_friction_ratio: 0.30463855756978059
  swing_clearance_mid: 0.21705046023839908
  cost_of_transport: 0.49393844893021877
  torque_cost: 3122.5929678787497
  zero_dynamics_eigenvalue: 0.6028908866927728
  impact_friction_ratio: 0.084894843756895114
  liftoff_velocity: 0.30551847324928616
provenance:
  command: rcbf gait library --clearance-floor 0.06 --descent-rate 0.1 --speed-min 0.3 --friction 0.5 --torso-max 0.6 --step-first 0.35 --step-spacing 0.05 --step-count 7 --max-seconds 60 --height-min -0.2 --height-max 0.2 --height-spacing 0.05 --out gaits/heights_grid/m20 (step 0.35 m, height 0.05 m, degree 5, started from rabbit_0.35.yaml)
  rcbf_version: 0.1.0
  git: 5f7d850-dirty
  date: 2026-12-22T10:33:40Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 3122.59
  max_constraint_violation: 5.07674e-06
  feasible: true
  evaluations: 1632
  seconds: 0.274501
  nlopt_status: 3
  settings.step_length: 0.35
  settings.step_height: 0.05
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
  constraint.periodicity: 9.70586e-07
  constraint.eigenvalue: -0.297109
  constraint.phase_velocity: -0.441378
  constraint.torque_q31: -0.836922
  constraint.torque_q32: -0.950145
  constraint.torque_q41: -0.854702
  constraint.torque_q42: -0.968962
  constraint.normal_force: -0.810336
  constraint.friction+: -0.197381
  constraint.friction-: -0.534874
  constraint.torso: -0.464237
  constraint.clearance: 7.41609e-07
  constraint.corner_current_back: -4.18493
  constraint.corner_target_near: -1.05577
  constraint.clearance_mid: -3.34101
  constraint.swing_descent: -17.4285
  constraint.impact_friction+: -0.582798
  constraint.impact_friction-: -0.413617
  constraint.liftoff: -0.347413
  constraint.speed_min: 5.07674e-06
