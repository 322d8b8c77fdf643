format: rcbf-gait-1
model:
  file: models/rabbit.yaml
  load_mass: 20
  load_position: 0.23999999999999999
  rotor_inertia: false
  femur_length: 0.40000000000000002
  tibia_length: 0.40000000000000002
phase:
  theta_plus: -0.53020055311867431
  theta_minus: 0.2737379392002684
bezier:
  degree: 5
  coefficients:
    q31: [-1.486885400614973, -2.1269002405902127, -0.70937218021239756, -0.30957359526016409, -0.51556638803352328, -0.12230768743047549]
    q32: [-0.12230768743047549, 0.20788157479447483, 1.5, -1.4999999999987079, -1.5, -1.486885400614973]
    q41: [1.2000012, 1.447288012117893, 0.36187136570257789, 1.113880892259326, 1.799999999998253, 0.078722758268890206]
    q42: [0.078722758268890206, -1.6490780992490233, 1.8, 1.8, 1.7999999999984737, 1.2000012]
properties:
  dtheta_plus: 0.38378313300168615
  step_length: 0.55000000000000016
  step_height: 0.20000000000000001
  step_duration: 723545.14671879157
  speed: 7.6014607035123912e-07
  max_abs_torque: 111.82156994112367
  min_normal_force_mg: 0.95170612850232195
  max_friction_ratio: 0.34932579969984717
  swing_clearance_mid: 0.1101963562142575
  cost_of_transport: 1.1873190404313709
  torque_cost: 12479050314.2628
  zero_dynamics_eigenvalue: 0.49720891038973852
  impact_friction_ratio: 0.018798126928847702
  liftoff_velocity: 0.024630154445982468
provenance:
  command: rcbf gait library --clearance-floor 0.06 --descent-rate 0.1 --speed-min 0.3 --friction 0.5 --torso-max 0.6 --reach-r1 0.5 --step-first 0.35 --step-spacing 0.05 --step-count 7 --max-seconds 60 --height-min -0.2 --height-max 0.2 --height-spacing 0.05 --out gaits/heights_grid/m20 --fallback gaits/heights_grid/m15 (step 0.55 m, height 0.2 m, degree 5, started from rabbit_0.55_+0.10.yaml)
  rcbf_version: 0.1.0
  git: 62c4aaf-dirty
  date: 2026-12-22T10:59:11Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 36042.9
  max_constraint_violation: 0.379895
  feasible: false
  evaluations: 526
  seconds: 0.108882
  nlopt_status: "stopped: nlopt roundoff-limited"
  settings.step_length: 0.55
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
  constraint.periodicity: -0.379895
  constraint.eigenvalue: -0.402791
  constraint.phase_velocity: 0.0750798
  constraint.torque_q31: 0.0416565
  constraint.torque_q32: -0.558982
  constraint.torque_q41: 0.0838381
  constraint.torque_q42: -0.938613
  constraint.normal_force: 0.101302
  constraint.friction+: -0.000651686
  constraint.friction-: 0.137649
  constraint.torso: 0.000384058
  constraint.reach: -0.4
  constraint.clearance: 0.0822823
  constraint.corner_current_back: -1.6978
  constraint.corner_target_near: -0.55032
  constraint.clearance_mid: -1.20393
  constraint.swing_descent: -13.897
  constraint.impact_friction+: -0.481117
  constraint.impact_friction-: -0.518706
  constraint.liftoff: -0.0633933
  constraint.speed_min: -0.174775
