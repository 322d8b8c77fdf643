format: rcbf-gait-1
model:
  file: models/rabbit.yaml
  load_mass: 15
  load_position: 0.23999999999999999
  rotor_inertia: false
  femur_length: 0.40000000000000002
  tibia_length: 0.40000000000000002
phase:
  theta_plus: -0.38189095070925716
  theta_minus: 0.26127105873378248
bezier:
  degree: 5
  coefficients:
    q31: [-1.2409621799764308, -1.975305178272424, -1.1371924689306365, 0.73434618588922529, 0.38676666012366101, -0.16001783184724916]
    q32: [-0.16001783184724916, -0.92834596896484334, 1.5, -0.7938457751044774, -1.4999999999823115, -1.2409621799764308]
    q41: [1.2000012, 1.5205695702264523, 2.4522893481496166e-12, 0, 0, 0.32443652262771583]
    q42: [0.32443652262771583, 0.73675265659681766, 1.7999999999972631, 1.8, 1.8, 1.2000012]
properties:
  dtheta_plus: 0.39859944647073309
  step_length: 0.44999999999999996
  step_height: 0.14999999999999999
  step_duration: 452358.0771342587
  speed: 9.9478714484508069e-07
  max_abs_torque: 129.65995646061739
  min_normal_force_mg: 1.0550567290918513
  max_friction_ratio: 0.35651617756386134
  swing_clearance_mid: 0.39472092004448667
  cost_of_transport: 1.1457173340418796
  torque_cost: 2988942220.013926
  zero_dynamics_eigenvalue: 0.44823121885285816
  impact_friction_ratio: 0.28952993092691581
  liftoff_velocity: 0.058427241741417377
provenance:
  command: rcbf gait library --clearance-floor 0.06 --descent-rate 0.1 --speed-min 0.3 --friction 0.5 --torso-max 0.6 --reach-r1 0.5 --step-first 0.35 --step-spacing 0.05 --step-count 7 --max-seconds 60 --height-min -0.2 --height-max 0.2 --height-spacing 0.05 --out gaits/heights_grid/m15 --fallback gaits/heights_grid/m10 (step 0.45 m, height 0.15 m, degree 5, started from rabbit_0.45_+0.10.yaml)
  rcbf_version: 0.1.0
  git: 62c4aaf-dirty
  date: 2026-12-22T10:58:28Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 19648
  max_constraint_violation: 0.208205
  feasible: false
  evaluations: 1137
  seconds: 0.259646
  nlopt_status: 3
  settings.step_length: 0.45
  settings.step_height: 0.15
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
  constraint.periodicity: -0.208205
  constraint.eigenvalue: -0.451769
  constraint.phase_velocity: -0.000107559
  constraint.torque_q31: -0.108769
  constraint.torque_q32: -0.70105
  constraint.torque_q41: 0.111208
  constraint.torque_q42: -0.959717
  constraint.normal_force: -0.608
  constraint.friction+: -0.123444
  constraint.friction-: 0.000296847
  constraint.torso: 0.0787776
  constraint.reach: 8.10721e-07
  constraint.clearance: 0.019362
  constraint.corner_current_back: -4.91518
  constraint.corner_target_near: -2.13814
  constraint.clearance_mid: -6.89442
  constraint.swing_descent: -21.4231
  constraint.impact_friction+: -0.202167
  constraint.impact_friction-: -0.758383
  constraint.liftoff: -0.114023
  constraint.speed_min: 0.0352829
