format: rcbf-gait-1
model:
  file: models/rabbit.yaml
  load_mass: 5
  load_position: 0.41999999999999998
  rotor_inertia: false
  femur_length: 0.40000000000000002
  tibia_length: 0.40000000000000002
phase:
  theta_plus: -0.17132716900995723
  theta_minus: 0.20837963401008805
bezier:
  degree: 5
  coefficients:
    q31: [-0.31620715425500373, -0.088321384229862576, -0.010073765552675128, 0.044238189378367689, 0.088971572605126503, 0.12767035827921622]
    q32: [0.12767035827921622, 0.10498887965649495, -0.38087238989223876, -0.81033353152454568, -0.66867410138492456, -0.31620715425500373]
    q41: [0.28513366868298262, 0.021228839643859465, 9.7383451251897035e-20, 0, 1.6786753087221058e-15, 0.15679224965463323]
    q42: [0.15679224965463323, 0.36831759898816763, 1.8, 1.7999999999999994, 1.1439641301424934, 0.28513366868298262]
properties:
  dtheta_plus: 0.81538508537785592
  step_length: 0.29999999999999999
  step_duration: 0.73756610024627689
  speed: 0.40674320565957212
  max_abs_torque: 15.547546409667685
  min_normal_force_mg: 0.69039728996028582
  max_friction_ratio: 0.3278752965193899
  swing_clearance_mid: 0.19737017168877571
  cost_of_transport: 0.15820529100023625
  torque_cost: 106.20491015422954
  zero_dynamics_eigenvalue: 0.69708063799574216
  impact_friction_ratio: 0.31038636339072662
  liftoff_velocity: 0.45013937897115974
provenance:
  command: rcbf gait grid --clearance-floor 0.06 --descent-rate 0.1 --out gaits/grid (load 5 kg at 0.42 m) (step 0.3 m, degree 5, started from the neighbouring load's rabbit_0.30.yaml)
  rcbf_version: 0.1.0
  git: ac2c052-dirty
  date: 2026-12-17T05:56:48Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 106.204
  max_constraint_violation: 5.88268e-06
  feasible: true
  evaluations: 555
  seconds: 0.291327
  nlopt_status: 3
  settings.step_length: 0.3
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
  constraint.periodicity: -5.88268e-06
  constraint.eigenvalue: -0.202919
  constraint.phase_velocity: -2.32731
  constraint.torque_q31: -0.994292
  constraint.torque_q32: -0.997911
  constraint.torque_q41: -0.997438
  constraint.torque_q42: -0.989256
  constraint.normal_force: -0.49039
  constraint.friction+: -0.212904
  constraint.friction-: -0.372513
  constraint.clearance: -4.42316e-08
  constraint.clearance_mid: -2.9474
  constraint.swing_descent: -5.51639
  constraint.impact_friction+: -0.869467
  constraint.impact_friction-: -0.276596
  constraint.liftoff: -0.42078
