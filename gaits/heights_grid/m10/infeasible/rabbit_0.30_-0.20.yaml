format: rcbf-gait-1
model:
  file: models/rabbit.yaml
  load_mass: 10
  load_position: 0.23999999999999999
  rotor_inertia: false
  femur_length: 0.40000000000000002
  tibia_length: 0.40000000000000002
phase:
  theta_plus: -0.00039044691152615579
  theta_minus: 0.46392641373877042
bezier:
  degree: 5
  coefficients:
    q31: [0.044247767018695948, 0.9037252656321294, -0.2952928794010905, 0.3322585236656932, 0.04495012244444313, -0.01908314540046599]
    q32: [-0.01908314540046599, 0.072128185087025912, -1.4851780824958414, -0.7128935724110681, -0.3373279576023841, 0.044247767018695948]
    q41: [0.10205911875785091, -0.63066590716088877, 0.140525010613582, 0, 0.72517252534834387, 1.1573546648967679]
    q42: [1.1573546648967679, 1.8979374798810662, 1.7999999999999843, 1.793872664025522, 0.53160245423544605, 0.10205911875785091]
properties:
  dtheta_plus: 0.34424307496783962
  step_length: 0.29999999999999993
  step_height: -0.20000000000000001
  step_duration: 332760.62281126424
  speed: 9.0154897976060845e-07
  max_abs_torque: 761.53961990939388
  min_normal_force_mg: -1.2916163630120827
  max_friction_ratio: 7.9905799998802305
  swing_clearance_mid: 0.20515527771483189
  cost_of_transport: 5.7092282070564266
  torque_cost: 432841802.66073745
  zero_dynamics_eigenvalue: -1.7161846703709251
  impact_friction_ratio: 0.075839932527892964
  liftoff_velocity: 0.66067856644620659
provenance:
  command: rcbf gait library --clearance-floor 0.06 --descent-rate 0.1 --speed-min 0.3 --friction 0.5 --torso-max 0.6 --step-first 0.3 --step-spacing 0.05 --step-count 8 --max-seconds 60 --height-min -0.2 --height-max 0.2 --height-spacing 0.05 --out gaits/heights_grid/m10 (step 0.3 m, height -0.2 m, degree 5, started from rabbit_0.30_-0.15.yaml)
  rcbf_version: 0.1.0
  git: 5f7d850-dirty
  date: 2026-12-22T10:32:50Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 3.00601e+08
  max_constraint_violation: 73.0536
  feasible: false
  evaluations: 1537
  seconds: 0.411496
  nlopt_status: 3
  settings.step_length: 0.3
  settings.step_height: -0.2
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
  constraint.periodicity: 4.42587
  constraint.eigenvalue: -2.61618
  constraint.phase_velocity: 73.0536
  constraint.torque_q31: 3.63839
  constraint.torque_q32: 4.73693
  constraint.torque_q41: 0.0165309
  constraint.torque_q42: 0.0454111
  constraint.normal_force: 2.97246
  constraint.friction+: 0.0368887
  constraint.friction-: 3.92239
  constraint.torso: -0.684306
  constraint.clearance: -0.0108633
  constraint.corner_previous_front: -0.115925
  constraint.corner_current_front: -4.91947
  constraint.clearance_mid: -3.10311
  constraint.swing_descent: -12.0494
  constraint.impact_friction+: -0.422945
  constraint.impact_friction-: -0.574191
  constraint.liftoff: -0.419799
  constraint.speed_min: 0.999995
