format: rcbf-gait-1
model:
  file: models/rabbit.yaml
  load_mass: 5
  load_position: 0.63
  rotor_inertia: false
  femur_length: 0.40000000000000002
  tibia_length: 0.40000000000000002
phase:
  theta_plus: -0.26906095541156894
  theta_minus: 0.30421466723240692
bezier:
  degree: 5
  coefficients:
    q31: [-0.52233987671682147, -0.37849926494576969, -0.11867553502553364, 0.027152127073245019, 0.033466925370694393, 0.17475738770661264]
    q32: [0.17475738770661264, 0.20385590838546383, 0.40489619166218693, -0.83345802686776216, -0.88103522280027846, -0.52233987671682147]
    q41: [0.29060265705443261, 0.22169999150125042, 2.5187318779994671e-17, 3.1870726371186322e-17, 0, 0.042959373495516061]
    q42: [0.042959373495516061, 0.16766841662891896, 9.1252765231837098e-17, 1.8, 1.1460647478243979, 0.29060265705443261]
properties:
  dtheta_plus: 0.96711561653284495
  step_length: 0.44999999999999996
  step_duration: 0.93944103457859041
  speed: 0.47900824366465811
  max_abs_torque: 24.891031697596098
  min_normal_force_mg: 0.68201344346379789
  max_friction_ratio: 0.45483350249845828
  swing_clearance_mid: 0.07844764209024474
  cost_of_transport: 0.14525400517424431
  torque_cost: 268.1785957214708
  zero_dynamics_eigenvalue: 0.61750311790854029
  impact_friction_ratio: 0.39112822747623177
  liftoff_velocity: 0.44002726285511518
provenance:
  command: rcbf gait grid --clearance-floor 0.06 --descent-rate 0.1 --out gaits/grid (load 5 kg at 0.63 m) (step 0.45 m, degree 5, started from the neighbouring load's rabbit_0.45.yaml)
  rcbf_version: 0.1.0
  git: ac2c052-dirty
  date: 2026-12-17T05:56:56Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 268.177
  max_constraint_violation: 4.45208e-06
  feasible: true
  evaluations: 615
  seconds: 0.291249
  nlopt_status: 3
  settings.step_length: 0.45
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
  constraint.periodicity: -4.45208e-06
  constraint.eigenvalue: -0.282497
  constraint.phase_velocity: -2.74258
  constraint.torque_q31: -0.972464
  constraint.torque_q32: -0.983053
  constraint.torque_q41: -0.991981
  constraint.torque_q42: -0.995526
  constraint.normal_force: -0.482011
  constraint.friction+: -0.0990042
  constraint.friction-: -0.425152
  constraint.clearance: -0.0230981
  constraint.clearance_mid: -0.568953
  constraint.swing_descent: -3.44227
  constraint.impact_friction+: -0.923036
  constraint.impact_friction-: -0.194522
  constraint.liftoff: -0.304909
