format: rcbf-gait-1
model:
  file: models/rabbit.yaml
  load_mass: 0
  rotor_inertia: false
  femur_length: 0.40000000000000002
  tibia_length: 0.40000000000000002
phase:
  theta_plus: -0.29683984623253545
  theta_minus: 0.47711025152584863
bezier:
  degree: 5
  coefficients:
    q31: [-0.5902563232619964, -0.54043561142047802, -0.16442755306665996, 0.099284823691271978, 0.11660484736227858, 0.27932653360711807]
    q32: [0.27932653360711807, 0.19961194814818051, 0.18202598769987666, -0.73815477302843668, -0.90000552034180314, -0.5902563232619964]
    q41: [0.21461786524313836, 0.20586342852768824, 2.4068642366555917e-16, 0, 1.8505713251398305e-15, 0.023352347021677513]
    q42: [0.023352347021677513, 0.20258936651033493, 0.87446693306136303, 1.8, 1.1950554202307457, 0.21461786524313836]
properties:
  dtheta_plus: 1.0946946559079331
  step_length: 0.60000000000000009
  step_height: -0.050000000000000003
  step_duration: 0.8706882630192051
  speed: 0.68911001271503947
  max_abs_torque: 19.155715320079945
  min_normal_force_mg: 0.47518061543059203
  max_friction_ratio: 0.50001332548481214
  swing_clearance_mid: 0.16234484350404499
  cost_of_transport: 0.12270572311493386
  torque_cost: 185.75064034401242
  zero_dynamics_eigenvalue: 0.45834941497648646
  impact_friction_ratio: 0.47267368411381366
  liftoff_velocity: 0.57228324817445908
provenance:
  command: rcbf gait library --clearance-floor 0.06 --descent-rate 0.1 --speed-min 0.3 --friction 0.5 --torso-max 0.6 --step-first 0.3 --step-spacing 0.05 --step-count 8 --max-seconds 60 --height-min -0.2 --height-max 0.2 --height-spacing 0.05 --out gaits/heights_grid/m0 (step 0.6 m, height -0.05 m, degree 5, started from rabbit_0.60.yaml)
  rcbf_version: 0.1.0
  git: 5f7d850-dirty
  date: 2026-12-22T10:32:04Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 185.751
  max_constraint_violation: 6.35638e-06
  feasible: true
  evaluations: 647
  seconds: 0.157127
  nlopt_status: 3
  settings.step_length: 0.6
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
  constraint.periodicity: 9.53415e-07
  constraint.eigenvalue: -0.441651
  constraint.phase_velocity: -8.14302
  constraint.torque_q31: -0.984019
  constraint.torque_q32: -0.989469
  constraint.torque_q41: -0.998958
  constraint.torque_q42: -0.994152
  constraint.normal_force: -0.275181
  constraint.friction+: 6.35638e-06
  constraint.friction-: -0.273628
  constraint.torso: -0.625082
  constraint.clearance: 1.3405e-06
  constraint.corner_previous_front: -0.620341
  constraint.corner_current_front: -2.2276
  constraint.clearance_mid: -2.2469
  constraint.swing_descent: -2.26738
  constraint.impact_friction+: -0.879386
  constraint.impact_friction-: -0.0247055
  constraint.liftoff: -0.295255
  constraint.speed_min: -1.29703
