format: rcbf-gait-1
model:
  file: models/rabbit.yaml
  load_mass: 5
  load_position: 0.23999999999999999
  rotor_inertia: false
  femur_length: 0.40000000000000002
  tibia_length: 0.40000000000000002
phase:
  theta_plus: -0.31956611048405609
  theta_minus: 0.2255014654395206
bezier:
  degree: 5
  coefficients:
    q31: [-1.0472366183083865, -1.7049256794524967, -0.86091478962843959, 0.57926079639488948, 0.35781448031566782, -0.15226037081778454]
    q32: [-0.15226037081778454, -0.95042441147982615, 0.50116112309706651, -1.5, -1.4999985, -1.0472366183083865]
    q41: [0.96411690747251055, 1.0613096350882787, 6.2188100196226663e-19, 0, 2.3576632691231416e-19, 0.26429956433845991]
    q42: [0.26429956433845991, 0.61332939056079838, 1.8, 0.48518207325582186, 1.8, 0.96411690747251055]
properties:
  dtheta_plus: 0.40569972530436865
  step_length: 0.40000000000000019
  step_height: 0.10000000000000001
  step_duration: 1.3333258836390889
  speed: 0.3000016761905705
  max_abs_torque: 78.443364543489082
  min_normal_force_mg: 0.87103429896457085
  max_friction_ratio: 0.30944749466281291
  swing_clearance_mid: 0.1193182363878319
  cost_of_transport: 0.66722083028118728
  torque_cost: 5610.7199772966896
  zero_dynamics_eigenvalue: 0.52762376512718956
  impact_friction_ratio: 0.28791326154452318
  liftoff_velocity: 0.15572293639380227
provenance:
  command: rcbf gait library --clearance-floor 0.06 --descent-rate 0.1 --speed-min 0.3 --friction 0.5 --torso-max 0.6 --step-first 0.3 --step-spacing 0.05 --step-count 8 --max-seconds 60 --height-min -0.2 --height-max 0.2 --height-spacing 0.05 --out gaits/heights_grid/m5 (step 0.4 m, height 0.1 m, degree 5, started from rabbit_0.40_+0.05.yaml)
  rcbf_version: 0.1.0
  git: 5f7d850-dirty
  date: 2026-12-22T10:32:22Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 5610.7
  max_constraint_violation: 1.9658e-07
  feasible: true
  evaluations: 4481
  seconds: 1.1023
  nlopt_status: 3
  settings.step_length: 0.4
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
  constraint.periodicity: 1.10109e-07
  constraint.eigenvalue: -0.372376
  constraint.phase_velocity: -2.49018
  constraint.torque_q31: -0.892305
  constraint.torque_q32: -0.91428
  constraint.torque_q41: -0.726517
  constraint.torque_q42: -0.986676
  constraint.normal_force: -0.671034
  constraint.friction+: -0.353631
  constraint.friction-: -0.257139
  constraint.torso: -8.40664e-08
  constraint.clearance: 1.9658e-07
  constraint.corner_current_back: -2.04168
  constraint.corner_target_near: -2.28652
  constraint.clearance_mid: -1.38636
  constraint.swing_descent: -26.1759
  constraint.impact_friction+: -0.203808
  constraint.impact_friction-: -0.757156
  constraint.liftoff: -0.288918
  constraint.speed_min: -3.31464e-07
