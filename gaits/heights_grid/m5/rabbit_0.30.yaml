format: rcbf-gait-1
model:
  file: models/rabbit.yaml
  load_mass: 5
  load_position: 0.23999999999999999
  rotor_inertia: false
  femur_length: 0.40000000000000002
  tibia_length: 0.40000000000000002
phase:
  theta_plus: -0.1717366754448752
  theta_minus: 0.20796447688137576
bezier:
  degree: 5
  coefficients:
    q31: [-0.31715204592168944, -0.088166670350384391, -0.014986470429343793, 0.059596089721203588, 0.087853435076999067, 0.12528895020954536]
    q32: [0.12528895020954536, 0.10346910260789453, -0.38595387931607039, -0.78808554229832295, -0.67240899979934909, -0.31715204592168944]
    q41: [0.28371090166101742, 0.016542958337977864, 6.4491076900692699e-17, 9.6330066006136586e-17, 0, 0.15823121405104965]
    q42: [0.15823121405104965, 0.36664550787921379, 1.8, 1.8, 1.1552045889177713, 0.28371090166101742]
properties:
  dtheta_plus: 0.81187983846071321
  step_length: 0.29999999999999988
  step_duration: 0.73474472803068713
  speed: 0.40830507325187665
  max_abs_torque: 15.456627445851932
  min_normal_force_mg: 0.68800342344272269
  max_friction_ratio: 0.32360411165320746
  swing_clearance_mid: 0.19804576413183395
  cost_of_transport: 0.15536620738361262
  torque_cost: 102.77243981530047
  zero_dynamics_eigenvalue: 0.69642071074604162
  impact_friction_ratio: 0.31233776135108227
  liftoff_velocity: 0.44872973246673331
provenance:
  command: rcbf gait library --clearance-floor 0.06 --descent-rate 0.1 --speed-min 0.3 --friction 0.5 --torso-max 0.6 --step-first 0.3 --step-spacing 0.05 --step-count 8 --max-seconds 60 --height-min -0.2 --height-max 0.2 --height-spacing 0.05 --out gaits/heights_grid/m5 (step 0.3 m, degree 5, started from rabbit_0.35.yaml)
  rcbf_version: 0.1.0
  git: 5f7d850-dirty
  date: 2026-12-22T10:32:11Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 102.772
  max_constraint_violation: 1.49044e-06
  feasible: true
  evaluations: 564
  seconds: 0.139631
  nlopt_status: 3
  settings.step_length: 0.3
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
  constraint.periodicity: -1.49044e-06
  constraint.eigenvalue: -0.203579
  constraint.phase_velocity: -2.41858
  constraint.torque_q31: -0.994265
  constraint.torque_q32: -0.997984
  constraint.torque_q41: -0.997737
  constraint.torque_q42: -0.989382
  constraint.normal_force: -0.488002
  constraint.friction+: -0.140206
  constraint.friction-: -0.301763
  constraint.torso: -0.969392
  constraint.clearance: -1.13958e-10
  constraint.clearance_mid: -2.96092
  constraint.swing_descent: -5.52729
  constraint.impact_friction+: -0.775396
  constraint.impact_friction-: -0.179128
  constraint.liftoff: -0.42815
  constraint.speed_min: -0.361024
