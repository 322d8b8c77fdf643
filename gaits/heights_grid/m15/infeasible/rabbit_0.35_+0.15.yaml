format: rcbf-gait-1
model:
  file: models/rabbit.yaml
  load_mass: 15
  load_position: 0.23999999999999999
  rotor_inertia: false
  femur_length: 0.40000000000000002
  tibia_length: 0.40000000000000002
phase:
  theta_plus: -0.37478554731356206
  theta_minus: 0.14072825186415616
bezier:
  degree: 5
  coefficients:
    q31: [-1.2834441477834058, -2.0737174336247195, -0.87461350219797451, -0.51458420640757629, 0.054935640195947474, -0.43295337744712142]
    q32: [-0.43295337744712142, -1.3557396117945402, 1.4999999999981972, -1.5, -1.4999999999976648, -1.2834441477834058]
    q41: [1.2000012, 1.7363232220062179, 4.4206821363246274e-12, 1.2035402242173061, 2.0802576675138518e-11, 0.53004725768286776]
    q42: [0.53004725768286776, 1.4291257928925241, 1.8, 1.7999999999997529, 1.7999999999980494, 1.2000012]
properties:
  dtheta_plus: 0.11368393391718791
  step_length: 0.34999999999999976
  step_height: 0.14999999999999999
  step_duration: 494893.46859686048
  speed: 7.0722291201848382e-07
  max_abs_torque: 91.424194003691667
  min_normal_force_mg: 1.0989026066627363
  max_friction_ratio: 0.22478374117370037
  swing_clearance_mid: 0.33092240171200327
  cost_of_transport: 1.0905704950676915
  torque_cost: 5306949389.0877333
  zero_dynamics_eigenvalue: 0.38663439106389108
  impact_friction_ratio: 0.16842868493217936
  liftoff_velocity: 0.02417135486968218
provenance:
  command: rcbf gait library --clearance-floor 0.06 --descent-rate 0.1 --speed-min 0.3 --friction 0.5 --torso-max 0.6 --reach-r1 0.5 --step-first 0.35 --step-spacing 0.05 --step-count 7 --max-seconds 60 --height-min -0.2 --height-max 0.2 --height-spacing 0.05 --out gaits/heights_grid/m15 --fallback gaits/heights_grid/m10 (step 0.35 m, height 0.15 m, degree 5, started from rabbit_0.35_+0.10.yaml)
  rcbf_version: 0.1.0
  git: 62c4aaf-dirty
  date: 2026-12-22T10:58:24Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 27545.4
  max_constraint_violation: 0.561559
  feasible: false
  evaluations: 1269
  seconds: 0.227735
  nlopt_status: 3
  settings.step_length: 0.35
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
  constraint.periodicity: -0.561559
  constraint.eigenvalue: -0.513366
  constraint.phase_velocity: -0.816837
  constraint.torque_q31: 0.00402132
  constraint.torque_q32: -0.591017
  constraint.torque_q41: 0.00488319
  constraint.torque_q42: -0.970385
  constraint.normal_force: -0.501447
  constraint.friction+: -0.0675335
  constraint.friction-: -0.19726
  constraint.torso: 0.0340379
  constraint.reach: -0.343332
  constraint.clearance: 0.0629132
  constraint.corner_current_back: -4.46615
  constraint.corner_target_near: -1.51104
  constraint.clearance_mid: -5.61845
  constraint.swing_descent: -23.3328
  constraint.impact_friction+: -0.326966
  constraint.impact_friction-: -0.659145
  constraint.liftoff: -0.121474
  constraint.speed_min: 0.0316865
