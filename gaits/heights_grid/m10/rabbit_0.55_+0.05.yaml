format: rcbf-gait-1
model:
  file: models/rabbit.yaml
  load_mass: 10
  load_position: 0.23999999999999999
  rotor_inertia: false
  femur_length: 0.40000000000000002
  tibia_length: 0.40000000000000002
phase:
  theta_plus: -0.3938684672515953
  theta_minus: 0.32563214376876293
bezier:
  degree: 5
  coefficients:
    q31: [-1.0995434373549131, -1.4043665476977909, -0.60557600467576411, 0.51253114937184552, -0.15385273113664039, -0.11180164965503164]
    q32: [-0.11180164965503164, -0.34603069373681883, -0.29787561361245557, -0.69551612334428736, -1.499999999999998, -1.0995434373549131]
    q41: [0.58121652739709218, 0.88570737555399437, 2.3509590541676007e-15, 4.7982794224455537e-15, 2.3072443613861641e-16, 0.044734174038045776]
    q42: [0.044734174038045776, 0.19602324809011937, 1.7999999999999876, 1.7999999999999972, 1.5794592125903146, 0.58121652739709218]
properties:
  dtheta_plus: 0.79857550340162331
  step_length: 0.54999999999999982
  step_height: 0.050000000000000003
  step_duration: 1.2990317026979221
  speed: 0.42339228431278497
  max_abs_torque: 61.327752220072426
  min_normal_force_mg: 0.78736757967076398
  max_friction_ratio: 0.49999954376852951
  swing_clearance_mid: 0.2130844519472806
  cost_of_transport: 0.30138120886062048
  torque_cost: 2123.8838188660156
  zero_dynamics_eigenvalue: 0.48336747666235663
  impact_friction_ratio: 0.30661427201762154
  liftoff_velocity: 0.25896084451151274
provenance:
  command: rcbf gait library --clearance-floor 0.06 --descent-rate 0.1 --speed-min 0.3 --friction 0.5 --torso-max 0.6 --step-first 0.3 --step-spacing 0.05 --step-count 8 --max-seconds 60 --height-min -0.2 --height-max 0.2 --height-spacing 0.05 --out gaits/heights_grid/m10 (step 0.55 m, height 0.05 m, degree 5, started from rabbit_0.55.yaml)
  rcbf_version: 0.1.0
  git: 5f7d850-dirty
  date: 2026-12-22T10:33:01Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 2123.87
  max_constraint_violation: 8.70313e-06
  feasible: true
  evaluations: 699
  seconds: 0.167992
  nlopt_status: 3
  settings.step_length: 0.55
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
  constraint.periodicity: -8.70313e-06
  constraint.eigenvalue: -0.416633
  constraint.phase_velocity: -1.61386
  constraint.torque_q31: -0.832833
  constraint.torque_q32: -0.96822
  constraint.torque_q41: -0.928081
  constraint.torque_q42: -0.991509
  constraint.normal_force: -0.587365
  constraint.friction+: 1.07527e-06
  constraint.friction-: -0.326385
  constraint.torso: -0.133281
  constraint.clearance: -5.13103e-07
  constraint.corner_current_back: -3.9383
  constraint.corner_target_near: -1.42109e-06
  constraint.clearance_mid: -3.26169
  constraint.swing_descent: -8.53492
  constraint.impact_friction+: -0.771178
  constraint.impact_friction-: -0.18489
  constraint.liftoff: -0.201693
  constraint.speed_min: -0.411413
