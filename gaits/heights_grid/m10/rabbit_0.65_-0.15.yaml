format: rcbf-gait-1
model:
  file: models/rabbit.yaml
  load_mass: 10
  load_position: 0.23999999999999999
  rotor_inertia: false
  femur_length: 0.40000000000000002
  tibia_length: 0.40000000000000002
phase:
  theta_plus: -0.20539081989844782
  theta_minus: 0.65725216012352206
bezier:
  degree: 5
  coefficients:
    q31: [-0.23231357362745159, -0.0095761206829002576, 0.13681759148863099, 0.21334878316340883, 0.45580992521686686, 0.61952455093513237]
    q32: [0.61952455093513237, 0.47722497084026427, -0.072111274540176698, -0.78280132235495159, -0.6431895397389088, -0.23231357362745159]
    q41: [0.13684143947781227, -0.023275401771541721, 9.0919947458015162e-17, 0, 0.012182882938434246, 0.15845115039658411]
    q42: [0.15845115039658411, 0.61888525789977544, 1.8, 1.8, 1.3180040009318181, 0.13684143947781227]
properties:
  dtheta_plus: 1.2738777885689694
  step_length: 0.64999999999999991
  step_height: -0.14999999999999999
  step_duration: 0.65563008973292869
  speed: 0.99141270386900304
  max_abs_torque: 31.470795192257
  min_normal_force_mg: 0.19999962401042751
  max_friction_ratio: 0.5000492854087869
  swing_clearance_mid: 0.24225541277110735
  cost_of_transport: 0.17043994601181689
  torque_cost: 108.47338699774227
  zero_dynamics_eigenvalue: 0.32549586831768246
  impact_friction_ratio: 0.3136517441301423
  liftoff_velocity: 0.74787245945546532
provenance:
  command: rcbf gait library --clearance-floor 0.06 --descent-rate 0.1 --speed-min 0.3 --friction 0.5 --torso-max 0.6 --step-first 0.3 --step-spacing 0.05 --step-count 8 --max-seconds 60 --height-min -0.2 --height-max 0.2 --height-spacing 0.05 --out gaits/heights_grid/m10 (step 0.65 m, height -0.15 m, degree 5, started from rabbit_0.65_-0.10.yaml)
  rcbf_version: 0.1.0
  git: 5f7d850-dirty
  date: 2026-12-22T10:33:12Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 108.473
  max_constraint_violation: 9.91465e-06
  feasible: true
  evaluations: 476
  seconds: 0.118076
  nlopt_status: 3
  settings.step_length: 0.65
  settings.step_height: -0.15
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
  constraint.periodicity: 7.31725e-07
  constraint.eigenvalue: -0.574504
  constraint.phase_velocity: -21.2796
  constraint.torque_q31: -0.993375
  constraint.torque_q32: -0.994995
  constraint.torque_q41: -0.99946
  constraint.torque_q42: -0.955982
  constraint.normal_force: 1.69001e-07
  constraint.friction+: 9.91465e-06
  constraint.friction-: -0.20001
  constraint.torso: -0.930837
  constraint.clearance: 8.37054e-07
  constraint.corner_previous_front: -0.177099
  constraint.corner_current_front: -3.65257
  constraint.clearance_mid: -3.84511
  constraint.swing_descent: -3.61522
  constraint.impact_friction+: -0.776359
  constraint.impact_friction-: -0.177807
  constraint.liftoff: -0.277149
  constraint.speed_min: -2.30471
