format: rcbf-gait-1
model:
  file: models/rabbit.yaml
  load_mass: 10
  load_position: 0.23999999999999999
  rotor_inertia: false
  femur_length: 0.40000000000000002
  tibia_length: 0.40000000000000002
phase:
  theta_plus: -0.374469753176495
  theta_minus: 0.20441010715692473
bezier:
  degree: 5
  coefficients:
    q31: [-1.1167649567825151, -2.4099862749310819, -0.080246368702872189, -1.1032994594051087, 0.83967859360568919, -0.15759974065576549]
    q32: [-0.15759974065576549, -1.5763993831325547, 1.2515373764797251, -1.4999999999946907, -1.4999999999999323, -1.1167649567825151]
    q41: [1.2000012, 1.4916393460350035, 0, 0.99735912188045206, 1.1142210794887345e-12, 0.43943048841333998]
    q42: [0.43943048841333998, 1.0004790154185637, 1.7999999999995249, 1.3557977961046253, 1.7999999999994378, 1.2000012]
properties:
  dtheta_plus: 0.1292529552095901
  step_length: 0.39999999999999997
  step_height: 0.14999999999999999
  step_duration: 551865.74429322197
  speed: 7.2481396813691079e-07
  max_abs_torque: 73.677783780292813
  min_normal_force_mg: 1.0253401623365752
  max_friction_ratio: 0.21821306277066066
  swing_clearance_mid: 0.21925483404014473
  cost_of_transport: 0.95496531400083406
  torque_cost: 3836797081.480628
  zero_dynamics_eigenvalue: 0.49908057229526936
  impact_friction_ratio: 0.47013948132793071
  liftoff_velocity: 0.038345380457806458
provenance:
  command: rcbf gait library --clearance-floor 0.06 --descent-rate 0.1 --speed-min 0.3 --friction 0.5 --torso-max 0.6 --step-first 0.3 --step-spacing 0.05 --step-count 8 --max-seconds 60 --height-min -0.2 --height-max 0.2 --height-spacing 0.05 --out gaits/heights_grid/m10 (step 0.4 m, height 0.15 m, degree 5, started from rabbit_0.40_+0.10.yaml)
  rcbf_version: 0.1.0
  git: 5f7d850-dirty
  date: 2026-12-22T10:32:54Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 15103
  max_constraint_violation: 0.417019
  feasible: false
  evaluations: 1139
  seconds: 0.337936
  nlopt_status: "stopped: nlopt roundoff-limited"
  settings.step_length: 0.4
  settings.step_height: 0.15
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
  constraint.periodicity: -0.417019
  constraint.eigenvalue: -0.400919
  constraint.phase_velocity: -1.4936
  constraint.torque_q31: -0.619271
  constraint.torque_q32: -0.897659
  constraint.torque_q41: -0.637236
  constraint.torque_q42: -0.988704
  constraint.normal_force: -0.74195
  constraint.friction+: -0.266366
  constraint.friction-: -0.306615
  constraint.torso: 0.0571323
  constraint.clearance: 0.0673967
  constraint.corner_current_back: -3.56081
  constraint.corner_target_near: -2.51827
  constraint.clearance_mid: -3.3851
  constraint.swing_descent: -35.0903
  constraint.impact_friction+: -0.027023
  constraint.impact_friction-: -0.877952
  constraint.liftoff: -0.21715
  constraint.speed_min: -0.202467
