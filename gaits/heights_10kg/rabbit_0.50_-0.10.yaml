format: rcbf-gait-1
model:
  file: models/rabbit.yaml
  load_mass: 10
  load_position: 0.23999999999999999
  rotor_inertia: false
  femur_length: 0.40000000000000002
  tibia_length: 0.40000000000000002
phase:
  theta_plus: -0.1689540359757879
  theta_minus: 0.48933941183639507
bezier:
  degree: 5
  coefficients:
    q31: [-0.17872134384865199, 0.051271466483215455, 0.10625018402752338, 0.15150844847000552, 0.25947123855677401, 0.3121752643275626]
    q32: [0.3121752643275626, 0.20075675846006802, -0.27252712711285998, -0.82019178002663096, -0.51370606634709692, -0.17872134384865199]
    q41: [0.13339358170020718, -0.051820232231676033, 0, 0, 0.2120260167080536, 0.46818726097214403]
    q42: [0.46818726097214403, 0.89622789525459345, 1.8, 1.8, 1.0719425273415313, 0.13339358170020718]
properties:
  dtheta_plus: 1.1024786689041257
  step_length: 0.49999999999999994
  step_height: -0.10000000000000001
  step_duration: 0.61583068853146572
  speed: 0.81191147065489666
  max_abs_torque: 20.627000157321476
  min_normal_force_mg: 0.19235711287040821
  max_friction_ratio: 0.46245737538085052
  swing_clearance_mid: 0.22627474837458561
  cost_of_transport: 0.15432515489356155
  torque_cost: 82.250075969408371
  zero_dynamics_eigenvalue: 0.37124174691363915
  impact_friction_ratio: 0.26848305460644456
  liftoff_velocity: 0.77899507650838318
provenance:
  command: rcbf gait library --clearance-floor 0.06 --descent-rate 0.1 --friction 0.5 --torso-max 0.6 --step-first 0.3 --step-spacing 0.05 --step-count 8 --max-seconds 60 --height-min -0.2 --height-max 0.2 --height-spacing 0.05 --out /tmp/heights_t6 (step 0.5 m, height -0.1 m, degree 5, started from rabbit_0.50_-0.05.yaml)
  rcbf_version: 0.1.0
  git: e2a947f-dirty
  date: 2026-12-22T08:27:54Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 82.2499
  max_constraint_violation: 6.06258e-06
  feasible: true
  evaluations: 494
  seconds: 0.131817
  nlopt_status: 3
  settings.step_length: 0.5
  settings.step_height: -0.1
  settings.stone_width: 0.05
  settings.corner_clearance: 0.02
  settings.speed: free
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
  constraint.periodicity: -4.1258e-06
  constraint.eigenvalue: -0.528758
  constraint.phase_velocity: -13.9883
  constraint.torque_q31: -0.997945
  constraint.torque_q32: -0.991972
  constraint.torque_q41: -0.998962
  constraint.torque_q42: -0.98109
  constraint.normal_force: 6.06258e-06
  constraint.friction+: -0.0075084
  constraint.friction-: -0.172046
  constraint.torso: -0.904689
  constraint.clearance: 9.08403e-08
  constraint.corner_previous_front: -0.250466
  constraint.corner_current_front: -3.37465
  constraint.clearance_mid: -3.52549
  constraint.swing_descent: -4.25468
  constraint.impact_friction+: -0.742198
  constraint.impact_friction-: -0.223598
  constraint.liftoff: -0.356783
