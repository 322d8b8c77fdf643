format: rcbf-gait-1
model:
  file: models/rabbit.yaml
  load_mass: 20
  load_position: 0.23999999999999999
  rotor_inertia: false
  femur_length: 0.40000000000000002
  tibia_length: 0.40000000000000002
phase:
  theta_plus: -0.59736265961582202
  theta_minus: 0.12068876465335507
bezier:
  degree: 5
  coefficients:
    q31: [-1.4087036369320649, -2.2343481347739274, -0.82107916460653685, 0.47424564131445018, 0.12153306899586709, -0.27396042322256831]
    q32: [-0.27396042322256831, -1.0018664069773648, 1.3255518022969559, -1.3086750551677893, -1.5, -1.4087036369320649]
    q41: [0.91433310553772151, 1.2501771047291075, 4.9547368551755566e-10, 1.7964863364278161e-10, 0, 0.080949526657082285]
    q42: [0.080949526657082285, 0.23108132762271894, 1.8, 1.8, 1.7999999996299478, 0.91433310553772151]
properties:
  dtheta_plus: 0
  step_length: 0.5
  step_height: 0.20000000000000001
  step_duration: 718051.42426917551
  speed: 6.9632895792790089e-07
  max_abs_torque: 115.77854041759799
  min_normal_force_mg: 0.64272509942039024
  max_friction_ratio: 0.86592385212558298
  swing_clearance_mid: 0.23581707182445522
  cost_of_transport: 1.3118922501018171
  torque_cost: 8201124660.333354
  zero_dynamics_eigenvalue: 0.45157133331686244
  impact_friction_ratio: 0.28033636293759562
  liftoff_velocity: 0
provenance:
  command: rcbf gait library --clearance-floor 0.06 --descent-rate 0.1 --speed-min 0.3 --friction 0.5 --torso-max 0.6 --reach-r1 0.5 --step-first 0.35 --step-spacing 0.05 --step-count 7 --max-seconds 60 --height-min -0.2 --height-max 0.2 --height-spacing 0.05 --out gaits/heights_grid/m20 --fallback gaits/heights_grid/m15 (step 0.5 m, height 0.2 m, degree 5, started from rabbit_0.50_+0.10.yaml)
  rcbf_version: 0.1.0
  git: 62c4aaf-dirty
  date: 2026-12-22T10:59:09Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 6.22467e+09
  max_constraint_violation: 179.395
  feasible: false
  evaluations: 834
  seconds: 0.221041
  nlopt_status: 3
  settings.step_length: 0.5
  settings.step_height: 0.2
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
  constraint.periodicity: -1.0531
  constraint.eigenvalue: -0.448429
  constraint.phase_velocity: 179.395
  constraint.torque_q31: -0.436507
  constraint.torque_q32: -0.671221
  constraint.torque_q41: -0.566162
  constraint.torque_q42: -0.970764
  constraint.normal_force: -0.44543
  constraint.friction+: -0.515469
  constraint.friction-: 0.265986
  constraint.torso: 0.111668
  constraint.reach: -0.4
  constraint.clearance: 0.24004
  constraint.corner_current_back: -4.49728
  constraint.corner_target_near: -0.428289
  constraint.clearance_mid: -3.71634
  constraint.swing_descent: -13.1916
  constraint.impact_friction+: -0.75137
  constraint.impact_friction-: -0.21151
  constraint.liftoff: -0.129362
  constraint.speed_min: 0.999997
