format: rcbf-gait-1
model:
  file: models/rabbit.yaml
  load_mass: 15
  load_position: 0.23999999999999999
  rotor_inertia: false
  femur_length: 0.40000000000000002
  tibia_length: 0.40000000000000002
phase:
  theta_plus: -0.35687584822047691
  theta_minus: 0.086242290440439379
bezier:
  degree: 5
  coefficients:
    q31: [-1.030969357203112, -1.6177394099267168, 0.039052021839872816, 0.09890758734404026, 0.25284197889237897, -0.23881503366290507]
    q32: [-0.23881503366290507, -0.97726531273753259, 1.3031043081561355, -0.086371974069461663, -1.5, -1.030969357203112]
    q41: [1.1700445304360314, 1.4753120573992935, 0, 0, 0, 0.4719721606774504]
    q42: [0.4719721606774504, 1.1100962219277883, 1.8, 1.8, 1.8, 1.1700445304360314]
properties:
  dtheta_plus: 0
  step_length: 0.30000000000000016
  step_height: 0.14999999999999999
  step_duration: 443118.13866091799
  speed: 6.7702035603098063e-07
  max_abs_torque: 84.78848332753968
  min_normal_force_mg: 0.44080588234273799
  max_friction_ratio: 0.26624654819811583
  swing_clearance_mid: 0.36630553972070951
  cost_of_transport: 1.1855882265612543
  torque_cost: 3236202611.5774055
  zero_dynamics_eigenvalue: 0.48807077491702888
  impact_friction_ratio: 0.34007732394514839
  liftoff_velocity: 0
provenance:
  command: rcbf gait library --clearance-floor 0.06 --descent-rate 0.1 --speed-min 0.3 --friction 0.5 --torso-max 0.6 --reach-r1 0.5 --step-first 0.3 --step-spacing 0.05 --step-count 8 --max-seconds 60 --height-min -0.2 --height-max 0.2 --height-spacing 0.05 --out gaits/heights_grid --loads 0,5,10,15,20 (load 15 kg) (step 0.3 m, height 0.15 m, degree 5, started from rabbit_0.30_+0.10.yaml)
  rcbf_version: 0.1.0
  git: 1323ce1-dirty
  date: 2026-12-22T11:14:34Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 1.99536e+09
  max_constraint_violation: 38.3377
  feasible: false
  evaluations: 1030
  seconds: 0.188004
  nlopt_status: 3
  settings.step_length: 0.3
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
  constraint.periodicity: -1.21629
  constraint.eigenvalue: -0.411929
  constraint.phase_velocity: 38.3377
  constraint.torque_q31: -0.924287
  constraint.torque_q32: -0.953918
  constraint.torque_q41: -0.379264
  constraint.torque_q42: -0.990216
  constraint.normal_force: -0.245426
  constraint.friction+: -0.198416
  constraint.friction-: -0.182603
  constraint.torso: -0.595131
  constraint.reach: 7.1302e-05
  constraint.clearance: 0.145463
  constraint.corner_current_back: -4.74434
  constraint.corner_target_near: -1.45787
  constraint.clearance_mid: -6.32611
  constraint.swing_descent: -32.446
  constraint.impact_friction+: -0.151407
  constraint.impact_friction-: -0.795344
  constraint.liftoff: -0.189865
  constraint.speed_min: 0.999997
