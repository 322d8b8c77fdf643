format: rcbf-gait-1
model:
  file: models/rabbit.yaml
  load_mass: 10
  load_position: 0.23999999999999999
  rotor_inertia: false
  femur_length: 0.40000000000000002
  tibia_length: 0.40000000000000002
phase:
  theta_plus: -0.47056809066526895
  theta_minus: 0.38660496758860213
bezier:
  degree: 5
  coefficients:
    q31: [-1.4018638647197896, -2.0350612519776865, -0.52564805375247936, 0.19648514933755898, -0.13917297971589185, -0.02605241205008213]
    q32: [-0.02605241205008213, 0.018284981094608924, 1.4048279344842667, -1.5, -1.4861386656142359, -1.4018638647197896]
    q41: [1.2, 1.4312063746868366, 0, 1.9889839070245818e-18, 1.3960198596084854, 0.16272321116832669]
    q42: [0.16272321116832669, -1.0176366007056068, 1.8, 1.7779770036238365, 1.7999530378208157, 1.2]
properties:
  dtheta_plus: 0.83330223260079761
  step_length: 0.6000000000000002
  step_height: 0.14999999999999999
  step_duration: 1.3364750566915715
  speed: 0.4489421609448464
  max_abs_torque: 148.63422332671223
  min_normal_force_mg: 0.38258173481185348
  max_friction_ratio: 0.50000007097607291
  swing_clearance_mid: 0.22647106592463478
  cost_of_transport: 0.8386967856630233
  torque_cost: 11042.918950460977
  zero_dynamics_eigenvalue: 0.51763488578430483
  impact_friction_ratio: 0.14727077416815018
  liftoff_velocity: 0.059711462358398887
provenance:
  command: rcbf gait library --clearance-floor 0.06 --descent-rate 0.1 --friction 0.5 --torso-max 0.6 --step-first 0.3 --step-spacing 0.05 --step-count 8 --max-seconds 60 --height-min -0.2 --height-max 0.2 --height-spacing 0.05 --out /tmp/heights_t6 (step 0.6 m, height 0.15 m, degree 5, started from rabbit_0.60_+0.10.yaml)
  rcbf_version: 0.1.0
  git: e2a947f-dirty
  date: 2026-12-22T08:27:59Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 11042.9
  max_constraint_violation: 2.34261e-06
  feasible: true
  evaluations: 1343
  seconds: 0.227904
  nlopt_status: 3
  settings.step_length: 0.6
  settings.step_height: 0.15
  settings.stone_width: 0.05
  settings.corner_clearance: 0.02
  settings.speed: free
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
  constraint.periodicity: -2.30146e-06
  constraint.eigenvalue: -0.382365
  constraint.phase_velocity: -1.6665
  constraint.torque_q31: -0.668183
  constraint.torque_q32: -0.723667
  constraint.torque_q41: -0.0181221
  constraint.torque_q42: -0.937597
  constraint.normal_force: -0.18258
  constraint.friction+: -0.33479
  constraint.friction-: 2.34261e-06
  constraint.torso: -1.01696e-12
  constraint.clearance: -1.69864e-13
  constraint.corner_current_back: -3.56328
  constraint.corner_target_near: -1.44129
  constraint.clearance_mid: -3.52942
  constraint.swing_descent: -14.905
  constraint.impact_friction+: -0.348965
  constraint.impact_friction-: -0.640364
  constraint.liftoff: -0.0741034
