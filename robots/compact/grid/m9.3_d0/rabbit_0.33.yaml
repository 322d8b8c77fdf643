format: rcbf-gait-1
model:
  file: models/compact.urdf
  load_mass: 9.3000000000000007
  load_position: 0
  rotor_inertia: false
  femur_length: 0.29999999999999999
  tibia_length: 0.35999999999999999
phase:
  theta_plus: -0.24025421050319901
  theta_minus: 0.26410686436304953
bezier:
  degree: 5
  coefficients:
    q31: [-0.46937590615661845, -0.25870536093071816, -0.051222056440158384, -0.034214813671872728, 0.016049335059080773, 0.14005347856474598]
    q32: [0.14005347856474598, 0.15037933854145016, 0.40688474713793965, -0.99221266255210783, -0.97691148371393832, -0.46937590615661845]
    q41: [0.22475226824490702, 0.03919168370257764, 7.5885723167448647e-17, 0.020785101495288338, 1.7997721483284049e-17, 0.032205384468881319]
    q42: [0.032205384468881319, 0.17979738375556337, 0.20963391787373936, 1.8, 1.3778571240506237, 0.22475226824490702]
properties:
  dtheta_plus: 1.0315956078895503
  step_length: 0.32833333333333331
  step_duration: 0.81121555867488515
  speed: 0.40474240147669688
  max_abs_torque: 13.131988185790169
  min_normal_force_mg: 0.96910535161547973
  max_friction_ratio: 0.34122463508243306
  swing_clearance_mid: 0.078678390472143533
  cost_of_transport: 0.1194472346249407
  torque_cost: 99.428918190715876
  zero_dynamics_eigenvalue: 0.67124714598563673
  impact_friction_ratio: 0.26699086182439807
  liftoff_velocity: 0.38140493970498623
provenance:
  command: rcbf robot init --model models/compact.urdf --out robots/compact --adaptive (load 9.3 kg at 0 m) (step 0.328333 m, degree 5, started from the neighbouring load's rabbit_0.33.yaml)
  rcbf_version: 0.1.0
  git: 635a951
  date: 2026-12-22T07:45:40Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 99.428
  max_constraint_violation: 2.80165e-06
  feasible: true
  evaluations: 556
  seconds: 0.18626
  nlopt_status: 3
  settings.step_length: 0.328333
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
  constraint.periodicity: -2.80165e-06
  constraint.eigenvalue: -0.228753
  constraint.phase_velocity: -2.81487
  constraint.torque_q31: -0.992336
  constraint.torque_q32: -0.993548
  constraint.torque_q41: -0.99746
  constraint.torque_q42: -0.99641
  constraint.normal_force: -0.769796
  constraint.friction+: -0.252294
  constraint.friction-: -0.439048
  constraint.clearance: -3.25594e-07
  constraint.clearance_mid: -0.918985
  constraint.swing_descent: -3.0182
  constraint.impact_friction+: -0.837649
  constraint.impact_friction-: -0.321739
  constraint.liftoff: -0.272827
