format: rcbf-gait-1
model:
  file: models/rabbit.yaml
  load_mass: 10
  load_position: 0.23999999999999999
  rotor_inertia: false
  femur_length: 0.40000000000000002
  tibia_length: 0.40000000000000002
phase:
  theta_plus: -0.69360309968611944
  theta_minus: -0.22841553236330434
bezier:
  degree: 5
  coefficients:
    q31: [-1.1160507618479851, -1.647760989232016, -0.30434997803604724, 0.2113270258133795, 0.013122538169305331, -0.34657259826735842]
    q32: [-0.34657259826735842, -1.074044754397903, -1.1188157443680136, -1.0573773989043, -1.5, -1.1160507618479851]
    q41: [0.69379895009377768, 0.51442042096742191, 9.8292863789668089e-10, 0.23465765357822335, 0, 0.085217757578154599]
    q42: [0.085217757578154599, 0.24550131964501287, 1.799999998355551, 1.7999999988629334, 1.8, 0.69379895009377768]
properties:
  dtheta_plus: 0
  step_length: 0.30000000000000004
  step_height: 0.20000000000000001
  step_duration: 465187.56732281682
  speed: 6.4490115616485317e-07
  max_abs_torque: 1339.7943818697381
  min_normal_force_mg: -6.3618396270326025
  max_friction_ratio: 26.67525377644953
  swing_clearance_mid: 0.22811966500106506
  cost_of_transport: 7.8260479437307842
  torque_cost: 374782955509.10876
  zero_dynamics_eigenvalue: 0.61844041031615926
  impact_friction_ratio: 0.34891483284101282
  liftoff_velocity: 0
provenance:
  command: rcbf gait library --clearance-floor 0.06 --descent-rate 0.1 --speed-min 0.3 --friction 0.5 --torso-max 0.6 --reach-r1 0.5 --touchdown-forward 0 --contact-pull-mass 200 --step-first 0.3 --step-spacing 0.05 --step-count 8 --max-seconds 60 --height-min -0.2 --height-max 0.2 --height-spacing 0.05 --out gaits/heights_grid_pull --loads 0,5,10,15,20 (load 10 kg) (step 0.3 m, height 0.2 m, degree 5, started from rabbit_0.30_+0.05.yaml)
  rcbf_version: 0.1.0
  git: 36f80cc-dirty
  date: 2026-12-22T13:40:59Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 1.44968e+09
  max_constraint_violation: 3644.98
  feasible: false
  evaluations: 1252
  seconds: 0.451753
  nlopt_status: 3
  settings.step_length: 0.3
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
  constraint.periodicity: -1.72461
  constraint.eigenvalue: -0.28156
  constraint.phase_velocity: 11.2552
  constraint.torque_q31: 3644.98
  constraint.torque_q32: 1020.59
  constraint.torque_q41: 607.023
  constraint.torque_q42: 10.618
  constraint.normal_force: 54.9234
  constraint.friction+: 17.7859
  constraint.friction-: 36.9375
  constraint.torso: -0.424801
  constraint.contact_pull: 75.3449
  constraint.reach: -0.4
  constraint.clearance: 0.452043
  constraint.corner_current_back: -3.79127
  constraint.corner_target_near: -0.972283
  constraint.clearance_mid: -3.56239
  constraint.swing_descent: -22.2333
  constraint.touchdown_forward: 3.17393
  constraint.impact_friction+: -0.801526
  constraint.impact_friction-: -0.142651
  constraint.liftoff: -0.412188
  constraint.speed_min: 0.999995
