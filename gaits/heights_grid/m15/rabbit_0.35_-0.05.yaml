format: rcbf-gait-1
model:
  file: models/rabbit.yaml
  load_mass: 15
  load_position: 0.23999999999999999
  rotor_inertia: false
  femur_length: 0.40000000000000002
  tibia_length: 0.40000000000000002
phase:
  theta_plus: -0.14163676531652053
  theta_minus: 0.31029561595570071
bezier:
  degree: 5
  coefficients:
    q31: [-0.1638664195685457, 0.051032092087150982, 0.075347049540989558, 0.0353559701988558, 0.13556097783673504, 0.11728832026713776]
    q32: [0.11728832026713776, -0.0082047807681738527, -0.41700332519182054, -0.89146872897605312, -0.46685567828769131, -0.1638664195685457]
    q41: [0.13635216578790202, -0.074682980656934017, 5.2441265602391827e-18, 0, 0.17314414657530325, 0.47790744866097751]
    q42: [0.47790744866097751, 0.91298283898535093, 1.7999999999999998, 1.8, 0.92165500939923406, 0.13635216578790202]
properties:
  dtheta_plus: 0.87270291243229614
  step_length: 0.34999999999999998
  step_height: -0.050000000000000003
  step_duration: 0.59112635742668862
  speed: 0.59208999159440612
  max_abs_torque: 15.307423268297834
  min_normal_force_mg: 0.19999827295068126
  max_friction_ratio: 0.38111945284072002
  swing_clearance_mid: 0.20986900082684751
  cost_of_transport: 0.15171487375082407
  torque_cost: 69.872720167328765
  zero_dynamics_eigenvalue: 0.47739090678508678
  impact_friction_ratio: 0.22391381898062673
  liftoff_velocity: 0.69939839913857316
provenance:
  command: rcbf gait library --clearance-floor 0.06 --descent-rate 0.1 --speed-min 0.3 --friction 0.5 --torso-max 0.6 --step-first 0.35 --step-spacing 0.05 --step-count 7 --max-seconds 60 --height-min -0.2 --height-max 0.2 --height-spacing 0.05 --out gaits/heights_grid/m15 (step 0.35 m, height -0.05 m, degree 5, started from rabbit_0.35.yaml)
  rcbf_version: 0.1.0
  git: 5f7d850-dirty
  date: 2026-12-22T10:33:19Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 69.8724
  max_constraint_violation: 6.29649e-06
  feasible: true
  evaluations: 884
  seconds: 0.208468
  nlopt_status: 3
  settings.step_length: 0.35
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
  constraint.periodicity: -5.42883e-06
  constraint.eigenvalue: -0.422609
  constraint.phase_velocity: -6.81691
  constraint.torque_q31: -0.999289
  constraint.torque_q32: -0.989586
  constraint.torque_q41: -0.998796
  constraint.torque_q42: -0.996013
  constraint.normal_force: 6.29649e-06
  constraint.friction+: -0.023775
  constraint.friction-: -0.176219
  constraint.torso: -0.916185
  constraint.clearance: -1.52537e-08
  constraint.corner_previous_front: -0.513863
  constraint.corner_current_front: -2.93241
  constraint.clearance_mid: -3.19738
  constraint.swing_descent: -5.0942
  constraint.impact_friction+: -0.706421
  constraint.impact_friction-: -0.269415
  constraint.liftoff: -0.463379
  constraint.speed_min: -0.973646
