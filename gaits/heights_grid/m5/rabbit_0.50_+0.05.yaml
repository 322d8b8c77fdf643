format: rcbf-gait-1
model:
  file: models/rabbit.yaml
  load_mass: 5
  load_position: 0.23999999999999999
  rotor_inertia: false
  femur_length: 0.40000000000000002
  tibia_length: 0.40000000000000002
phase:
  theta_plus: -0.35628257756387499
  theta_minus: 0.29708929291263586
bezier:
  degree: 5
  coefficients:
    q31: [-1.0464916593863318, -1.2271943111876868, -0.61871549820153471, 0.50293275224632705, -0.13622323779670562, -0.1177930428295178]
    q32: [-0.1177930428295178, -0.33957509974261346, -0.51043799771704768, -0.63427527334448064, -1.4999999999999052, -1.0464916593863318]
    q41: [0.61532521670941698, 0.73042015910055214, 0, 5.9793924301362704e-14, 0, 0.064671724548810525]
    q42: [0.064671724548810525, 0.22843267610681045, 1.8, 1.8, 1.7999999999998395, 0.61532521670941698]
properties:
  dtheta_plus: 0.78056406114075161
  step_length: 0.5
  step_height: 0.050000000000000003
  step_duration: 1.2304876967116825
  speed: 0.40634294949570371
  max_abs_torque: 47.706269433318809
  min_normal_force_mg: 0.67000008215654583
  max_friction_ratio: 0.46218870204558499
  swing_clearance_mid: 0.21936353580949608
  cost_of_transport: 0.27237493234354349
  torque_cost: 1428.7523690543774
  zero_dynamics_eigenvalue: 0.49245605101466988
  impact_friction_ratio: 0.29034132354811654
  liftoff_velocity: 0.3009145732724256
provenance:
  command: rcbf gait library --clearance-floor 0.06 --descent-rate 0.1 --speed-min 0.3 --friction 0.5 --torso-max 0.6 --step-first 0.3 --step-spacing 0.05 --step-count 8 --max-seconds 60 --height-min -0.2 --height-max 0.2 --height-spacing 0.05 --out gaits/heights_grid/m5 (step 0.5 m, height 0.05 m, degree 5, started from rabbit_0.50.yaml)
  rcbf_version: 0.1.0
  git: 5f7d850-dirty
  date: 2026-12-22T10:32:28Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 1428.75
  max_constraint_violation: 2.7237e-06
  feasible: true
  evaluations: 547
  seconds: 0.129172
  nlopt_status: 3
  settings.step_length: 0.5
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
  constraint.periodicity: -2.7237e-06
  constraint.eigenvalue: -0.407544
  constraint.phase_velocity: -1.76251
  constraint.torque_q31: -0.898848
  constraint.torque_q32: -0.963416
  constraint.torque_q41: -0.932806
  constraint.torque_q42: -0.982855
  constraint.normal_force: -0.469999
  constraint.friction+: -0.0253331
  constraint.friction-: -0.332535
  constraint.torso: -0.199504
  constraint.clearance: -2.27535e-09
  constraint.corner_current_back: -4.27112
  constraint.corner_target_near: -1.23699e-09
  constraint.clearance_mid: -3.38727
  constraint.swing_descent: -10.4949
  constraint.impact_friction+: -0.758997
  constraint.impact_friction-: -0.201344
  constraint.liftoff: -0.254057
  constraint.speed_min: -0.354505
