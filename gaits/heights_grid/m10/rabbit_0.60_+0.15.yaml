format: rcbf-gait-1
model:
  file: models/rabbit.yaml
  load_mass: 10
  load_position: 0.23999999999999999
  rotor_inertia: false
  femur_length: 0.40000000000000002
  tibia_length: 0.40000000000000002
phase:
  theta_plus: -0.46797019909555027
  theta_minus: 0.3880129488337366
bezier:
  degree: 5
  coefficients:
    q31: [-1.3514574038423128, -1.9952159151650801, -0.87654000078797645, 0.73174565299690575, -0.10527424742160071, 0.046415732842114032]
    q32: [0.046415732842114032, 0.14034925701028569, 1.038884799871598, -1.4806235249118713, -1.4927872756099767, -1.3514574038423128]
    q41: [1.2, 1.4904109034970425, 0, 0, 1.2995633680990213, 0.11622002248971956]
    q42: [0.11622002248971956, -1.0997714914276497, 1.7968121672841972, 1.7074847352700115, 1.5607445558482347, 1.2]
properties:
  dtheta_plus: 0.81944273869180362
  step_length: 0.59999999999999998
  step_height: 0.14999999999999999
  step_duration: 1.3794351847667308
  speed: 0.43496063216733372
  max_abs_torque: 150.00000641531921
  min_normal_force_mg: 0.36225792178796651
  max_friction_ratio: 0.50000015220329896
  swing_clearance_mid: 0.15817810272306376
  cost_of_transport: 0.82797779389906245
  torque_cost: 10905.612264482179
  zero_dynamics_eigenvalue: 0.49767968327754114
  impact_friction_ratio: 0.26317182064525968
  liftoff_velocity: 0.063869817904623635
provenance:
  command: rcbf gait library --clearance-floor 0.06 --descent-rate 0.1 --speed-min 0.3 --friction 0.5 --torso-max 0.6 --step-first 0.3 --step-spacing 0.05 --step-count 8 --max-seconds 60 --height-min -0.2 --height-max 0.2 --height-spacing 0.05 --out gaits/heights_grid/m10 (step 0.6 m, height 0.15 m, degree 5, started from rabbit_0.60_+0.10.yaml)
  rcbf_version: 0.1.0
  git: 5f7d850-dirty
  date: 2026-12-22T10:33:08Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 10905.6
  max_constraint_violation: 5.49746e-06
  feasible: true
  evaluations: 3384
  seconds: 0.84629
  nlopt_status: 3
  settings.step_length: 0.6
  settings.step_height: 0.15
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
  constraint.periodicity: -2.41147e-06
  constraint.eigenvalue: -0.40232
  constraint.phase_velocity: -1.87104
  constraint.torque_q31: -0.706626
  constraint.torque_q32: -0.759563
  constraint.torque_q41: 5.49746e-06
  constraint.torque_q42: -0.941929
  constraint.normal_force: -0.162256
  constraint.friction+: -0.362258
  constraint.friction-: 2.23495e-06
  constraint.torso: -4.51302e-09
  constraint.clearance: 2.19321e-09
  constraint.corner_current_back: -2.77244
  constraint.corner_target_near: -2.50163
  constraint.clearance_mid: -2.16356
  constraint.swing_descent: -14.7363
  constraint.impact_friction+: -0.22903
  constraint.impact_friction-: -0.738042
  constraint.liftoff: -0.074985
  constraint.speed_min: -0.449943
