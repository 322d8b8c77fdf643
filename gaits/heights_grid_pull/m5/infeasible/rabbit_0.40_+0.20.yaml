format: rcbf-gait-1
model:
  file: models/rabbit.yaml
  load_mass: 5
  load_position: 0.23999999999999999
  rotor_inertia: false
  femur_length: 0.40000000000000002
  tibia_length: 0.40000000000000002
phase:
  theta_plus: -0.46190002671370356
  theta_minus: 0.13289263811962787
bezier:
  degree: 5
  coefficients:
    q31: [-1.0819526970532702, -1.5058926934985939, -0.16324662633857509, 0.86334711442028833, 0.43454816734514268, 0.044163739939711566]
    q32: [0.044163739939711566, -0.39582736282491121, 1.4999999999995037, -0.030667598564878044, -1.4999999999970013, -1.0819526970532702]
    q41: [1.2000012, 1.3422114030314027, 1.1732481305926079e-12, 5.6739335452249406e-13, 5.8578231014591413e-13, 0.13735365568069907]
    q42: [0.13735365568069907, 0.28210988842321544, 1.8, 1.8, 1.8, 1.2000012]
properties:
  dtheta_plus: 0
  step_length: 0.39999999999999991
  step_height: 0.20000000000000001
  step_duration: 594792.66483333055
  speed: 6.7250324970313089e-07
  max_abs_torque: 107.9842680754935
  min_normal_force_mg: 0.40442880320834124
  max_friction_ratio: 0.76175796869349066
  swing_clearance_mid: 0.28752022738001282
  cost_of_transport: 1.4500831527256091
  torque_cost: 6408667288.4301786
  zero_dynamics_eigenvalue: 0.50892984423623433
  impact_friction_ratio: 0.25969971576916628
  liftoff_velocity: 0
provenance:
  command: rcbf gait library --clearance-floor 0.06 --descent-rate 0.1 --speed-min 0.3 --friction 0.5 --torso-max 0.6 --reach-r1 0.5 --touchdown-forward 0 --contact-pull-mass 200 --step-first 0.3 --step-spacing 0.05 --step-count 8 --max-seconds 60 --height-min -0.2 --height-max 0.2 --height-spacing 0.05 --out gaits/heights_grid_pull --loads 0,5,10,15,20 (load 5 kg) (step 0.4 m, height 0.2 m, degree 5, started from rabbit_0.40_+0.10.yaml)
  rcbf_version: 0.1.0
  git: 36f80cc-dirty
  date: 2026-12-22T13:41:53Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 5.83369e+09
  max_constraint_violation: 148.836
  feasible: false
  evaluations: 616
  seconds: 0.180031
  nlopt_status: "stopped: nlopt roundoff-limited"
  settings.step_length: 0.4
  settings.step_height: 0.2
  settings.stone_width: 0.05
  settings.corner_clearance: 0.02
  settings.speed: free
  settings.reach_R1: 0.5
  settings.speed_min: 0.3
  settings.contact_pull_mass: 200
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
  constraint.periodicity: -1.34806
  constraint.eigenvalue: -0.39107
  constraint.phase_velocity: 148.836
  constraint.torque_q31: -0.495956
  constraint.torque_q32: -0.786157
  constraint.torque_q41: -0.310919
  constraint.torque_q42: -0.971022
  constraint.normal_force: -0.205139
  constraint.friction+: -0.274532
  constraint.friction-: 0.161985
  constraint.torso: -0.259379
  constraint.contact_pull: -0.405139
  constraint.reach: 0.000749841
  constraint.clearance: 0.240895
  constraint.corner_current_back: -4.73894
  constraint.corner_target_near: -1.74625
  constraint.clearance_mid: -4.7504
  constraint.swing_descent: -24.3896
  constraint.touchdown_forward: -14.8157
  constraint.impact_friction+: -0.232585
  constraint.impact_friction-: -0.735308
  constraint.liftoff: -0.174108
  constraint.speed_min: 0.999997
