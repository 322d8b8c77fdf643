format: rcbf-gait-1
model:
  file: models/compact.urdf
  load_mass: 2.3000000000000003
  load_position: 0
  rotor_inertia: false
  femur_length: 0.29999999999999999
  tibia_length: 0.35999999999999999
phase:
  theta_plus: -0.17300049107643056
  theta_minus: 0.20236457021473439
bezier:
  degree: 5
  coefficients:
    q31: [-0.31957276853126715, -0.075002550244442606, 0.021684683246743153, 0.022947470356598717, 0.086532426946519067, 0.11698192214578501]
    q32: [0.11698192214578501, 0.061878571824025903, -0.35136161821510875, -0.93085371200040512, -0.77302243572954876, -0.31957276853126715]
    q41: [0.25603030376236707, -0.023513298822771367, 7.6499361334730297e-21, 2.2800594018841821e-17, 6.2642375239020109e-21, 0.14394507313877675]
    q42: [0.14394507313877675, 0.38676221900966307, 1.7999999999999985, 1.8, 1.3216509079546421, 0.25603030376236707]
properties:
  dtheta_plus: 0.91145144068015393
  step_length: 0.245
  step_duration: 0.62424376892610234
  speed: 0.39247488272326347
  max_abs_torque: 12.636640266696004
  min_normal_force_mg: 0.60759445765643116
  max_friction_ratio: 0.30504325202954097
  swing_clearance_mid: 0.17173653523062293
  cost_of_transport: 0.13780975271121601
  torque_cost: 55.076296410838957
  zero_dynamics_eigenvalue: 0.70166038075258053
  impact_friction_ratio: 0.21920503491860374
  liftoff_velocity: 0.40767759143708476
provenance:
  command: rcbf robot init --model models/compact.urdf --out robots/compact --adaptive (load 2.3 kg at 0 m) (step 0.245 m, degree 5, started from the neighbouring load's rabbit_0.24.yaml)
  rcbf_version: 0.1.0
  git: 635a951
  date: 2026-12-22T07:45:35Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 55.0758
  max_constraint_violation: 3.81148e-06
  feasible: true
  evaluations: 506
  seconds: 0.160569
  nlopt_status: 3
  settings.step_length: 0.245
  settings.speed: free
  settings.degree: 5
  settings.torque_limit: 150
  settings.min_normal_fraction: 0.2
  settings.friction: 0.6
  settings.clearance_mid: 0.041
  settings.clearance_floor: 0.049
  settings.max_eigenvalue: 0.9
  settings.samples: 26
  settings.steps: 100
  settings.final_steps: 400
  settings.final_samples: 201
  constraint.periodicity: -3.81148e-06
  constraint.eigenvalue: -0.19834
  constraint.phase_velocity: -3.65709
  constraint.torque_q31: -0.997417
  constraint.torque_q32: -0.998487
  constraint.torque_q41: -0.999223
  constraint.torque_q42: -0.992903
  constraint.normal_force: -0.407589
  constraint.friction+: -0.224262
  constraint.friction-: -0.329332
  constraint.clearance: -3.86863e-07
  constraint.clearance_mid: -3.1887
  constraint.swing_descent: -5.30163
  constraint.impact_friction+: -0.800205
  constraint.impact_friction-: -0.371963
  constraint.liftoff: -0.333103
