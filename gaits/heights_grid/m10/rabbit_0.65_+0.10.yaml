format: rcbf-gait-1
model:
  file: models/rabbit.yaml
  load_mass: 10
  load_position: 0.23999999999999999
  rotor_inertia: false
  femur_length: 0.40000000000000002
  tibia_length: 0.40000000000000002
phase:
  theta_plus: -0.48916022899129052
  theta_minus: 0.40391833263160359
bezier:
  degree: 5
  coefficients:
    q31: [-1.3587706493002591, -1.7024245923504662, -1.0251049635626197, 0.40338472824767596, -0.57827479830861028, -0.094146707900774951]
    q32: [-0.094146707900774951, 0.35985411810352524, 0.28936825320115717, -1.5, -1.5, -1.3587706493002591]
    q41: [0.92024022187270049, 1.3195910479896711, 0, 1.0330305828012672e-15, 1.2428361816321647, 0.17714946231952028]
    q42: [0.17714946231952028, -1.0327422628312453, 1.8, 1.8, 1.5713171542252371, 0.92024022187270049]
properties:
  dtheta_plus: 1.1324661238450864
  step_length: 0.65000000000000013
  step_height: 0.10000000000000001
  step_duration: 1.2090817103599463
  speed: 0.537598074994033
  max_abs_torque: 130.67471976503336
  min_normal_force_mg: 0.20000003503368502
  max_friction_ratio: 0.47779189616419548
  swing_clearance_mid: 0.17093164384469078
  cost_of_transport: 0.56802376189956361
  torque_cost: 5796.0211780881864
  zero_dynamics_eigenvalue: 0.55634387320138534
  impact_friction_ratio: 0.37211566456192696
  liftoff_velocity: 0.075690091190902892
provenance:
  command: rcbf gait library --clearance-floor 0.06 --descent-rate 0.1 --speed-min 0.3 --friction 0.5 --torso-max 0.6 --step-first 0.3 --step-spacing 0.05 --step-count 8 --max-seconds 60 --height-min -0.2 --height-max 0.2 --height-spacing 0.05 --out gaits/heights_grid/m10 (step 0.65 m, height 0.1 m, degree 5, started from rabbit_0.65_+0.05.yaml)
  rcbf_version: 0.1.0
  git: 5f7d850-dirty
  date: 2026-12-22T10:33:09Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 5796.02
  max_constraint_violation: 2.01059e-06
  feasible: true
  evaluations: 1477
  seconds: 0.366519
  nlopt_status: 3
  settings.step_length: 0.65
  settings.step_height: 0.1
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
  constraint.periodicity: -1.65345e-06
  constraint.eigenvalue: -0.343656
  constraint.phase_velocity: -3.88914
  constraint.torque_q31: -0.726984
  constraint.torque_q32: -0.799518
  constraint.torque_q41: -0.241068
  constraint.torque_q42: -0.907833
  constraint.normal_force: 2.01059e-06
  constraint.friction+: -0.176055
  constraint.friction-: -0.0239434
  constraint.torso: 3.75912e-08
  constraint.clearance: 1.91387e-09
  constraint.corner_current_back: -3.09597
  constraint.corner_target_near: -5.59226e-08
  constraint.clearance_mid: -2.41863
  constraint.swing_descent: -6.71717
  constraint.impact_friction+: -0.81736
  constraint.impact_friction-: -0.119855
  constraint.liftoff: -0.0577482
  constraint.speed_min: -0.792022
