format: rcbf-gait-1
model:
  file: models/rabbit.yaml
  load_mass: 5
  load_position: 0.23999999999999999
  rotor_inertia: false
  femur_length: 0.40000000000000002
  tibia_length: 0.40000000000000002
phase:
  theta_plus: -0.1717366754971423
  theta_minus: 0.20796447682659647
bezier:
  degree: 5
  coefficients:
    q31: [-0.31715204591911683, -0.08816667031776762, -0.014986469752029594, 0.059596089931164713, 0.087853434944781025, 0.12528895004964416]
    q32: [0.12528895004964416, 0.10346910242206095, -0.38595387835171702, -0.78808554157693633, -0.67240899965949319, -0.31715204591911683]
    q41: [0.28371090141097982, 0.016542958041122102, 4.5897141991464306e-17, 0, 3.1157913073613856e-16, 0.15823121412093533]
    q42: [0.15823121412093533, 0.36664550802492235, 1.8, 1.8, 1.1552045881415487, 0.28371090141097982]
properties:
  dtheta_plus: 0.81187983803550956
  step_length: 0.29999999999999988
  step_duration: 0.73474472903360122
  speed: 0.40830507269454713
  max_abs_torque: 15.456627451556352
  min_normal_force_mg: 0.68800342449082919
  max_friction_ratio: 0.3236041113576818
  swing_clearance_mid: 0.19804576413196495
  cost_of_transport: 0.15536620713314722
  torque_cost: 102.77243981540131
  zero_dynamics_eigenvalue: 0.6964207107946585
  impact_friction_ratio: 0.31233776140027314
  liftoff_velocity: 0.44872973219187007
provenance:
  command: rcbf gait library --clearance-floor 0.06 --descent-rate 0.1 --speed-min 0.3 --friction 0.5 --torso-max 0.6 --reach-r1 0.5 --step-first 0.3 --step-spacing 0.05 --step-count 8 --max-seconds 60 --height-min -0.2 --height-max 0.2 --height-spacing 0.05 --out gaits/heights_grid --loads 0,5,10,15,20 (load 5 kg) (step 0.3 m, degree 5, started from rabbit_0.35.yaml)
  rcbf_version: 0.1.0
  git: 1323ce1-dirty
  date: 2026-12-22T11:14:10Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 102.772
  max_constraint_violation: 1.49044e-06
  feasible: true
  evaluations: 564
  seconds: 0.0882039
  nlopt_status: 3
  settings.step_length: 0.3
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
  constraint.reach: -0.4
  constraint.clearance: -1.13997e-10
  constraint.clearance_mid: -2.96092
  constraint.swing_descent: -5.52729
  constraint.impact_friction+: -0.775396
  constraint.impact_friction-: -0.179128
  constraint.liftoff: -0.42815
  constraint.speed_min: -0.361024
