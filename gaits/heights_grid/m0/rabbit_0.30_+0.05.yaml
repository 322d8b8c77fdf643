format: rcbf-gait-1
model:
  file: models/rabbit.yaml
  load_mass: 0
  rotor_inertia: false
  femur_length: 0.40000000000000002
  tibia_length: 0.40000000000000002
phase:
  theta_plus: -0.24357015812723493
  theta_minus: 0.14777011674662394
bezier:
  degree: 5
  coefficients:
    q31: [-0.90160998621996535, -0.82158556585170062, -0.44907157029731587, 0.050350770872490902, -0.25770207319474198, -0.30012265696972307]
    q32: [-0.30012265696972307, -0.48834533960455928, -0.80822114914618004, -1.2286181757503263, -1.4560171648713893, -0.90160998621996535]
    q41: [0.64586733210269687, 0.46948903282370114, 2.5982333316375717e-16, 0, 7.7402156593717663e-16, 0.22557322334992994]
    q42: [0.22557322334992994, 0.54381547066675162, 1.8, 1.8, 1.8, 0.64586733210269687]
properties:
  dtheta_plus: 0.60322740772211025
  step_length: 0.3000000000000001
  step_height: 0.050000000000000003
  step_duration: 0.93835669984499437
  speed: 0.31970784675972008
  max_abs_torque: 36.083038580122434
  min_normal_force_mg: 0.38662443658655921
  max_friction_ratio: 0.50002032780041306
  swing_clearance_mid: 0.21783367132357667
  cost_of_transport: 0.40163626546614212
  torque_cost: 1101.0707992559287
  zero_dynamics_eigenvalue: 0.51674731859332779
  impact_friction_ratio: 0.1018915501161296
  liftoff_velocity: 0.43876641163108959
provenance:
  command: rcbf gait library --clearance-floor 0.06 --descent-rate 0.1 --speed-min 0.3 --friction 0.5 --torso-max 0.6 --step-first 0.3 --step-spacing 0.05 --step-count 8 --max-seconds 60 --height-min -0.2 --height-max 0.2 --height-spacing 0.05 --out gaits/heights_grid/m0 (step 0.3 m, height 0.05 m, degree 5, started from rabbit_0.30.yaml)
  rcbf_version: 0.1.0
  git: 5f7d850-dirty
  date: 2026-12-22T10:31:39Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 1101.07
  max_constraint_violation: 7.70626e-06
  feasible: true
  evaluations: 1463
  seconds: 0.346092
  nlopt_status: 3
  settings.step_length: 0.3
  settings.step_height: 0.05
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
  constraint.periodicity: 5.03998e-07
  constraint.eigenvalue: -0.383253
  constraint.phase_velocity: -1.41236
  constraint.torque_q31: -0.952481
  constraint.torque_q32: -0.942134
  constraint.torque_q41: -0.958249
  constraint.torque_q42: -0.954232
  constraint.normal_force: -0.186625
  constraint.friction+: 7.70626e-06
  constraint.friction-: -0.386632
  constraint.torso: -0.394056
  constraint.clearance: 7.78493e-07
  constraint.corner_current_back: -4.11756
  constraint.corner_target_near: -0.440275
  constraint.clearance_mid: -3.35667
  constraint.swing_descent: -19.2747
  constraint.impact_friction+: -0.598791
  constraint.impact_friction-: -0.396058
  constraint.liftoff: -0.508252
  constraint.speed_min: -0.0656908
