format: rcbf-gait-1
model:
  file: models/rabbit.yaml
  load_mass: 5
  load_position: 0.23999999999999999
  rotor_inertia: false
  femur_length: 0.40000000000000002
  tibia_length: 0.40000000000000002
phase:
  theta_plus: -0.37091494616321996
  theta_minus: 0.40309592778256065
bezier:
  degree: 5
  coefficients:
    q31: [-0.9464878035078278, -1.1577615624029201, -0.48935342375914859, 0.26043585813532627, -0.15353919979312655, -0.016618123915765726]
    q32: [-0.016618123915765726, -0.20867227912551586, -0.22374322240025246, -0.12534513583775087, -1.2671606260567472, -0.9464878035078278]
    q41: [0.32344070119615775, 0.56439470363081068, 0, 1.6090237866042689e-17, 9.3173624197973037e-20, 0.011723089903594799]
    q42: [0.011723089903594799, 0.16920409460449826, 1.3796787790047975, 1.1190943524099044, 1.3188357131565636, 0.32344070119615775]
properties:
  dtheta_plus: 0.91275853386528971
  step_length: 0.59999999999999987
  step_duration: 1.1307583874156801
  speed: 0.53061733317873927
  max_abs_torque: 57.677502983213309
  min_normal_force_mg: 0.44794288974449875
  max_friction_ratio: 0.49999998489071823
  swing_clearance_mid: 0.16080048512257938
  cost_of_transport: 0.17212747088666558
  torque_cost: 789.33021320486307
  zero_dynamics_eigenvalue: 0.47608257579121593
  impact_friction_ratio: 0.48816203985810547
  liftoff_velocity: 0.42271257125838502
provenance:
  command: rcbf gait library --clearance-floor 0.06 --descent-rate 0.1 --speed-min 0.3 --friction 0.5 --torso-max 0.6 --step-first 0.3 --step-spacing 0.05 --step-count 8 --max-seconds 60 --height-min -0.2 --height-max 0.2 --height-spacing 0.05 --out gaits/heights_grid/m5 (step 0.6 m, degree 5, started from rabbit_0.55.yaml)
  rcbf_version: 0.1.0
  git: 5f7d850-dirty
  date: 2026-12-22T10:32:13Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 789.328
  max_constraint_violation: 2.36981e-06
  feasible: true
  evaluations: 4336
  seconds: 1.0316
  nlopt_status: 3
  settings.step_length: 0.6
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
  constraint.periodicity: -2.36981e-06
  constraint.eigenvalue: -0.423917
  constraint.phase_velocity: -3.84365
  constraint.torque_q31: -0.927392
  constraint.torque_q32: -0.852146
  constraint.torque_q41: -0.996606
  constraint.torque_q42: -0.993109
  constraint.normal_force: -0.247942
  constraint.friction+: 7.61397e-08
  constraint.friction-: -0.309191
  constraint.torso: -0.171653
  constraint.clearance: -0.0781456
  constraint.clearance_mid: -2.21601
  constraint.swing_descent: -2.94897
  constraint.impact_friction+: -0.888004
  constraint.impact_friction-: -0.0106381
  constraint.liftoff: -0.255863
  constraint.speed_min: -0.768746
