format: rcbf-gait-1
model:
  file: models/rabbit.yaml
  load_mass: 15
  load_position: 0.20999999999999999
  rotor_inertia: false
  femur_length: 0.40000000000000002
  tibia_length: 0.40000000000000002
phase:
  theta_plus: -0.30579423207270068
  theta_minus: 0.33281053789501852
bezier:
  degree: 5
  coefficients:
    q31: [-0.64218477726068834, -0.55145037427615584, -0.1571072537014494, 0.10707989330961878, -0.070095324851896942, 0.11536436993783394]
    q32: [0.11536436993783394, 0.094816886070377665, 0.4992993857196999, -0.75745438471795934, -1.0973245134960259, -0.64218477726068834]
    q41: [0.26868391741276565, 0.22914930292970248, 0, 0, 1.8064163446324111e-16, 0.030795162951159392]
    q42: [0.030795162951159392, 0.17076821766899639, 0, 1.8, 1.2704999032097131, 0.26868391741276565]
properties:
  dtheta_plus: 0.94573599205861425
  step_length: 0.50000000000000011
  step_duration: 1.078968513438495
  speed: 0.46340555240725462
  max_abs_torque: 35.99990484157685
  min_normal_force_mg: 0.72591588261826767
  max_friction_ratio: 0.53854732718939413
  swing_clearance_mid: 0.088132864105621378
  cost_of_transport: 0.17888207176517737
  torque_cost: 497.63751909968732
  zero_dynamics_eigenvalue: 0.57547498480994019
  impact_friction_ratio: 0.37695959942657387
  liftoff_velocity: 0.4521989649305474
provenance:
  command: rcbf gait grid --clearance-floor 0.06 --descent-rate 0.1 --out gaits/grid (load 15 kg at 0.21 m) (step 0.5 m, degree 5, started from the neighbouring load's rabbit_0.50.yaml)
  rcbf_version: 0.1.0
  git: ac2c052-dirty
  date: 2026-12-17T05:56:45Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 497.635
  max_constraint_violation: 3.49957e-06
  feasible: true
  evaluations: 505
  seconds: 0.221534
  nlopt_status: 3
  settings.step_length: 0.5
  settings.speed: free
  settings.degree: 5
  settings.torque_limit: 150
  settings.min_normal_fraction: 0.2
  settings.friction: 0.6
  settings.clearance_mid: 0.05
  settings.clearance_floor: 0.06
  settings.max_eigenvalue: 0.9
  settings.samples: 26
  settings.steps: 100
  settings.final_steps: 400
  settings.final_samples: 201
  constraint.periodicity: -3.49957e-06
  constraint.eigenvalue: -0.324525
  constraint.phase_velocity: -1.98596
  constraint.torque_q31: -0.9424
  constraint.torque_q32: -0.942945
  constraint.torque_q41: -0.983302
  constraint.torque_q42: -0.989518
  constraint.normal_force: -0.525913
  constraint.friction+: -0.0446082
  constraint.friction-: -0.533299
  constraint.clearance: -0.0647433
  constraint.clearance_mid: -0.762657
  constraint.swing_descent: -3.41275
  constraint.impact_friction+: -0.914165
  constraint.impact_friction-: -0.208704
  constraint.liftoff: -0.291605
