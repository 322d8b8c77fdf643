format: rcbf-gait-1
model:
  file: models/rabbit.yaml
  load_mass: 0
  rotor_inertia: false
  femur_length: 0.40000000000000002
  tibia_length: 0.40000000000000002
phase:
  theta_plus: -0.59382404837375624
  theta_minus: 0.35917398314251642
bezier:
  degree: 5
  coefficients:
    q31: [-1.6253245209696399, -2.1635640292925706, -0.54302836096469809, 0.52154297193024768, -0.58658861209707525, -0.14000937683716685]
    q32: [-0.14000937683716685, 0.28262781759233413, 1.037944959301746, -1.5, -1.4999999999948828, -1.6253245209696399]
    q41: [1.1999999994178672, 1.5910247741250862, 6.6059076091196101e-10, 1.0869159565440878e-09, 1.593737197505313, 0.13536577418546658]
    q42: [0.13536577418546658, -1.4115621919851822, 1.7999999998822822, 1.425154898372933, 1.6957050484084084, 1.1999999994178672]
properties:
  dtheta_plus: 0.71488113233927053
  step_length: 0.64999999999999991
  step_height: 0.20000000000000001
  step_duration: 784635.44977225037
  speed: 8.2841018741718848e-07
  max_abs_torque: 83.170978296932361
  min_normal_force_mg: 0.41877580522368629
  max_friction_ratio: 0.53979444738832927
  swing_clearance_mid: 0.10579619097896265
  cost_of_transport: 0.82716213477841116
  torque_cost: 3534599257.7031579
  zero_dynamics_eigenvalue: 0.47079153236309895
  impact_friction_ratio: 0.38413214547999958
  liftoff_velocity: 0.034667147942845783
provenance:
  command: rcbf gait library --clearance-floor 0.06 --descent-rate 0.1 --speed-min 0.3 --friction 0.5 --torso-max 0.6 --step-first 0.3 --step-spacing 0.05 --step-count 8 --max-seconds 60 --height-min -0.2 --height-max 0.2 --height-spacing 0.05 --out gaits/heights_grid/m0 (step 0.65 m, height 0.2 m, degree 5, started from rabbit_0.65_+0.15.yaml)
  rcbf_version: 0.1.0
  git: 5f7d850-dirty
  date: 2026-12-22T10:32:08Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 3.02682e+09
  max_constraint_violation: 54.0052
  feasible: false
  evaluations: 772
  seconds: 0.201803
  nlopt_status: 3
  settings.step_length: 0.65
  settings.step_height: 0.2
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
  constraint.periodicity: -0.291607
  constraint.eigenvalue: -0.429208
  constraint.phase_velocity: 54.0052
  constraint.torque_q31: -0.808591
  constraint.torque_q32: -0.790509
  constraint.torque_q41: -0.199238
  constraint.torque_q42: -0.918625
  constraint.normal_force: 0.0692501
  constraint.friction+: -0.205641
  constraint.friction-: 0.0769831
  constraint.torso: 2.13413e-08
  constraint.clearance: 0.0910352
  constraint.corner_current_back: -2.19294
  constraint.corner_target_near: 5.71066e-08
  constraint.clearance_mid: -1.11592
  constraint.swing_descent: -6.67504
  constraint.impact_friction+: -0.825334
  constraint.impact_friction-: -0.108162
  constraint.liftoff: -0.0452829
  constraint.speed_min: 0.999996
