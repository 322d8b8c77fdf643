format: rcbf-gait-1
model:
  file: models/rabbit.yaml
  load_mass: 15
  load_position: 0.23999999999999999
  rotor_inertia: false
  femur_length: 0.40000000000000002
  tibia_length: 0.40000000000000002
phase:
  theta_plus: -0.38088519192555131
  theta_minus: 0.29729689793257347
bezier:
  degree: 5
  coefficients:
    q31: [-1.1802267018688972, -1.8158056491702315, -0.60853021708939492, 0.25443728033681018, 0.2295330116511837, -0.085025223740370248]
    q32: [-0.085025223740370248, -0.67532963011530822, 1.3073704991733375, -1.5, -1.5, -1.1802267018688972]
    q41: [0.92857060550580572, 1.1877332471565571, 3.4873934625235647e-21, 0, 3.646212140133746e-21, 0.094531828965001258]
    q42: [0.094531828965001258, 0.25862106414912545, 1.8, 0.70134849485375128, 1.8, 0.92857060550580572]
properties:
  dtheta_plus: 0.54824036876220505
  step_length: 0.49999999999999983
  step_height: 0.10000000000000001
  step_duration: 1.4222451636827618
  speed: 0.35155682913717901
  max_abs_torque: 102.86461014324269
  min_normal_force_mg: 1.1211864894998098
  max_friction_ratio: 0.36238308394370139
  swing_clearance_mid: 0.16704207688425526
  cost_of_transport: 0.6216065996714274
  torque_cost: 7167.220528893954
  zero_dynamics_eigenvalue: 0.49902082998051378
  impact_friction_ratio: 0.060973889936330739
  liftoff_velocity: 0.10978382932712119
provenance:
  command: rcbf gait library --clearance-floor 0.06 --descent-rate 0.1 --speed-min 0.3 --friction 0.5 --torso-max 0.6 --step-first 0.35 --step-spacing 0.05 --step-count 7 --max-seconds 60 --height-min -0.2 --height-max 0.2 --height-spacing 0.05 --out gaits/heights_grid/m15 (step 0.5 m, height 0.1 m, degree 5, started from rabbit_0.50_+0.05.yaml)
  rcbf_version: 0.1.0
  git: 5f7d850-dirty
  date: 2026-12-22T10:33:28Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 7167.22
  max_constraint_violation: 1.81662e-06
  feasible: true
  evaluations: 5325
  seconds: 0.874674
  nlopt_status: 3
  settings.step_length: 0.5
  settings.step_height: 0.1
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
  constraint.periodicity: -1.81662e-06
  constraint.eigenvalue: -0.400979
  constraint.phase_velocity: -0.692373
  constraint.torque_q31: -0.762243
  constraint.torque_q32: -0.816081
  constraint.torque_q41: -0.529726
  constraint.torque_q42: -0.973829
  constraint.normal_force: -0.921186
  constraint.friction+: -0.306676
  constraint.friction-: -0.253558
  constraint.torso: 3.2081e-12
  constraint.clearance: -7.00273e-13
  constraint.corner_current_back: -2.4373
  constraint.corner_target_near: -2.35558
  constraint.clearance_mid: -2.34084
  constraint.swing_descent: -17.7761
  constraint.impact_friction+: -0.438212
  constraint.impact_friction-: -0.559934
  constraint.liftoff: -0.148008
  constraint.speed_min: -0.171895
