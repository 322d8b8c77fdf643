format: rcbf-gait-1
model:
  file: models/rabbit.yaml
  load_mass: 20
  load_position: 0.23999999999999999
  rotor_inertia: false
  femur_length: 0.40000000000000002
  tibia_length: 0.40000000000000002
phase:
  theta_plus: -0.52889860383422405
  theta_minus: 0.27448301529683522
bezier:
  degree: 5
  coefficients:
    q31: [-1.5274455523145194, -2.2166571635386858, -0.31773457581457809, -0.41088931709159754, -0.46963811468118727, -0.12406586578992046]
    q32: [-0.12406586578992046, 0.22631193185219184, 1.4327341542283887, -1.4999999998587807, -1.4999999998854678, -1.5274455523145194]
    q41: [1.1999961358389424, 1.6177638185227008, 0, 0, 1.3206420650820336, 1.0518630783499817e-09]
    q42: [1.0518630783499817e-09, -1.6259516991393155, 1.8, 1.8, 1.8, 1.1999961358389424]
properties:
  dtheta_plus: 0.28260865197548457
  step_length: 0.55000000000000016
  step_height: 0.20000000000000001
  step_duration: 755179.03061844432
  speed: 7.2830412087791237e-07
  max_abs_torque: 90.320575174748711
  min_normal_force_mg: 1.0595148715107796
  max_friction_ratio: 0.31088742801346075
  swing_clearance_mid: 0.2404100892173375
  cost_of_transport: 0.8273659310862248
  torque_cost: 4589753653.7170305
  zero_dynamics_eigenvalue: 0.41557808606533619
  impact_friction_ratio: 0.15297449779594416
  liftoff_velocity: 0.018913849815473407
provenance:
  command: rcbf gait library --clearance-floor 0.06 --descent-rate 0.1 --speed-min 0.3 --friction 0.5 --torso-max 0.6 --step-first 0.35 --step-spacing 0.05 --step-count 7 --max-seconds 60 --height-min -0.2 --height-max 0.2 --height-spacing 0.05 --out gaits/heights_grid/m20 (step 0.55 m, height 0.2 m, degree 5, started from rabbit_0.55_+0.15.yaml)
  rcbf_version: 0.1.0
  git: 5f7d850-dirty
  date: 2026-12-22T10:33:50Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 2.25179e+09
  max_constraint_violation: 21.6724
  feasible: false
  evaluations: 642
  seconds: 0.120167
  nlopt_status: "stopped: nlopt roundoff-limited"
  settings.step_length: 0.55
  settings.step_height: 0.2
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
  constraint.periodicity: -0.485252
  constraint.eigenvalue: -0.484422
  constraint.phase_velocity: 21.6724
  constraint.torque_q31: -0.54242
  constraint.torque_q32: -0.874687
  constraint.torque_q41: 2.18082e-05
  constraint.torque_q42: -0.969048
  constraint.normal_force: -0.383519
  constraint.friction+: -0.32521
  constraint.friction-: -0.2326
  constraint.torso: 0.0129981
  constraint.clearance: 0.102832
  constraint.corner_current_back: -3.81257
  constraint.corner_target_near: -0.12927
  constraint.clearance_mid: -3.8082
  constraint.swing_descent: -11.5183
  constraint.impact_friction+: -0.645466
  constraint.impact_friction-: -0.343035
  constraint.liftoff: -0.0536736
  constraint.speed_min: 0.999996
