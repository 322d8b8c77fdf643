format: rcbf-gait-1
model:
  file: models/rabbit.yaml
  load_mass: 0
  rotor_inertia: false
  femur_length: 0.40000000000000002
  tibia_length: 0.40000000000000002
phase:
  theta_plus: -0.30311766820832486
  theta_minus: 0.33618556593911197
bezier:
  degree: 5
  coefficients:
    q31: [-0.74400760691340984, -0.71816306200603952, -0.39603748075779244, 0.1193652470000129, -0.10092045488843857, 0.023581791455141332]
    q32: [0.023581791455141332, -0.00037007389466814367, -0.1874551160124398, -0.45578942212033813, -1.0223932668295999, -0.74400760691340984]
    q41: [0.29829988459027057, 0.36560136072311245, 0, 4.2351647362715017e-22, 2.541098841762901e-21, 0.041727556148041939]
    q42: [0.041727556148041939, 0.17091318380021486, 0.99979742639098812, 1.1524397996099749, 1.0481302525031946, 0.29829988459027057]
properties:
  dtheta_plus: 1.0024087055339179
  step_length: 0.5
  step_duration: 0.93456582320808224
  speed: 0.53500779461809445
  max_abs_torque: 30.985107220441748
  min_normal_force_mg: 0.49846232715788624
  max_friction_ratio: 0.58636619730667872
  swing_clearance_mid: 0.10142419920334983
  cost_of_transport: 0.11355491833526121
  torque_cost: 311.60420883409597
  zero_dynamics_eigenvalue: 0.56662880405783478
  impact_friction_ratio: 0.44450425285361728
  liftoff_velocity: 0.44024910877181617
provenance:
  command: rcbf gait library --out gaits/library (step 0.5 m, degree 5, started from rabbit_0.45.yaml)
  rcbf_version: 0.1.0
  git: d53ae2a-dirty
  date: 2026-12-13T12:38:24Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 311.603
  max_constraint_violation: 1.66011e-06
  feasible: true
  evaluations: 2805
  seconds: 1.10598
  nlopt_status: 3
  settings.step_length: 0.5
  settings.speed: free
  settings.degree: 5
  settings.torque_limit: 150
  settings.min_normal_fraction: 0.2
  settings.friction: 0.6
  settings.clearance_mid: 0.05
  settings.clearance_floor: 0.02
  settings.max_eigenvalue: 0.9
  settings.samples: 26
  settings.steps: 100
  settings.final_steps: 400
  settings.final_samples: 201
  constraint.periodicity: -1.66011e-06
  constraint.eigenvalue: -0.333371
  constraint.phase_velocity: -4.4285
  constraint.torque_q31: -0.95733
  constraint.torque_q32: -0.966554
  constraint.torque_q41: -0.987629
  constraint.torque_q42: -0.992842
  constraint.normal_force: -0.298462
  constraint.friction+: -0.00679556
  constraint.friction-: -0.350534
  constraint.clearance: -0.151591
  constraint.clearance_mid: -1.02848
  constraint.swing_descent: -6.76995
  constraint.impact_friction+: -0.954459
  constraint.impact_friction-: -0.142091
  constraint.liftoff: -0.294538
