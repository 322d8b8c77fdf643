format: rcbf-gait-1
model:
  file: models/rabbit.yaml
  load_mass: 15
  load_position: 0.23999999999999999
  rotor_inertia: false
  femur_length: 0.40000000000000002
  tibia_length: 0.40000000000000002
phase:
  theta_plus: -0.33996719057599378
  theta_minus: 0.50085486367771181
bezier:
  degree: 5
  coefficients:
    q31: [-0.6080532031675604, -0.69193307940632587, 0.08562650339601377, -0.026976359723362726, 0.071644321110309883, 0.30458017637066903]
    q32: [0.30458017637066903, 0.064165381213607042, 0.86732695267651561, -0.9883198408969347, -1.022716389983388, -0.6080532031675604]
    q41: [0.16314853245168298, 0.20889679088138868, 7.7719248548595948e-19, 0, 6.6512766369330998e-15, 0.019525881882635352]
    q42: [0.019525881882635352, 0.30115742169064502, 0.13126564342235475, 1.7999999999999867, 1.1873669556845898, 0.16314853245168298]
properties:
  dtheta_plus: 0.89790585047936866
  step_length: 0.65000000000000002
  step_height: -0.050000000000000003
  step_duration: 1.1663559090405133
  speed: 0.55729129930392651
  max_abs_torque: 37.995673642281034
  min_normal_force_mg: 0.55325642604384273
  max_friction_ratio: 0.50000000990031568
  swing_clearance_mid: 0.11734768863363698
  cost_of_transport: 0.15033034200131076
  torque_cost: 547.98820243224793
  zero_dynamics_eigenvalue: 0.41576479476045841
  impact_friction_ratio: 0.43688068866614344
  liftoff_velocity: 0.5021290134247236
provenance:
  command: rcbf gait library --clearance-floor 0.06 --descent-rate 0.1 --speed-min 0.3 --friction 0.5 --torso-max 0.6 --reach-r1 0.5 --step-first 0.35 --step-spacing 0.05 --step-count 7 --max-seconds 60 --height-min -0.2 --height-max 0.2 --height-spacing 0.05 --out gaits/heights_grid/m15 --fallback gaits/heights_grid/m10 (step 0.65 m, height -0.05 m, degree 5, started from rabbit_0.65.yaml)
  rcbf_version: 0.1.0
  git: 62c4aaf-dirty
  date: 2026-12-22T10:58:36Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 547.986
  max_constraint_violation: 2.6105e-06
  feasible: true
  evaluations: 971
  seconds: 0.160754
  nlopt_status: 3
  settings.step_length: 0.65
  settings.step_height: -0.05
  settings.stone_width: 0.05
  settings.corner_clearance: 0.02
  settings.speed: free
  settings.reach_R1: 0.5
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
  constraint.periodicity: -2.6105e-06
  constraint.eigenvalue: -0.484235
  constraint.phase_velocity: -2.95186
  constraint.torque_q31: -0.935993
  constraint.torque_q32: -0.983262
  constraint.torque_q41: -0.998086
  constraint.torque_q42: -0.99416
  constraint.normal_force: -0.353255
  constraint.friction+: -5.27066e-08
  constraint.friction-: -0.404859
  constraint.torso: -0.596594
  constraint.reach: -0.4
  constraint.clearance: -1.49875e-08
  constraint.corner_previous_front: -0.640974
  constraint.corner_current_front: -1.56509
  constraint.clearance_mid: -1.34695
  constraint.swing_descent: -1.9976
  constraint.impact_friction+: -0.858525
  constraint.impact_friction-: -0.0578404
  constraint.liftoff: -0.242196
  constraint.speed_min: -0.857657
