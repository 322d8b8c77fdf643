format: rcbf-gait-1
model:
  file: models/compact.urdf
  load_mass: 9.3000000000000007
  load_position: 0.33000000000000002
  rotor_inertia: false
  femur_length: 0.29999999999999999
  tibia_length: 0.35999999999999999
phase:
  theta_plus: -0.20528928530236348
  theta_minus: 0.23414958802358207
bezier:
  degree: 5
  coefficients:
    q31: [-0.35750054518236707, -0.11417331066353836, 0.034571351374074813, -0.012493484513876529, 0.067829144348863571, 0.17655693854185375]
    q32: [0.17655693854185375, 0.16882654510697395, -0.036477775729466227, -0.99419358829647742, -0.85718574046711016, -0.35750054518236707]
    q41: [0.23627206487763885, -0.0059460984217920287, 4.3555056282228144e-19, 0.002975086502060945, 5.3483647126117774e-16, 0.062894240612195618]
    q42: [0.062894240612195618, 0.25169830160482742, 1.4775459162474065, 1.7999999999999998, 1.340195451910895, 0.23627206487763885]
properties:
  dtheta_plus: 0.972473408856104
  step_length: 0.28666666666666663
  step_duration: 0.77292356288221975
  speed: 0.37088617870270529
  max_abs_torque: 13.589359184542435
  min_normal_force_mg: 0.89981993005861938
  max_friction_ratio: 0.30863914408925214
  swing_clearance_mid: 0.15175704167269757
  cost_of_transport: 0.138184835120023
  torque_cost: 84.762023107766012
  zero_dynamics_eigenvalue: 0.701223780436801
  impact_friction_ratio: 0.23958067700578548
  liftoff_velocity: 0.37414450577613756
provenance:
  command: rcbf robot init --model models/compact.urdf --out robots/compact --adaptive (load 9.3 kg at 0.33 m) (step 0.286667 m, degree 5, started from the neighbouring load's rabbit_0.29.yaml)
  rcbf_version: 0.1.0
  git: 635a951
  date: 2026-12-22T07:45:51Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 84.7599
  max_constraint_violation: 9.9519e-06
  feasible: true
  evaluations: 538
  seconds: 0.172741
  nlopt_status: 3
  settings.step_length: 0.286667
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
  constraint.periodicity: -9.9519e-06
  constraint.eigenvalue: -0.198776
  constraint.phase_velocity: -2.26345
  constraint.torque_q31: -0.996274
  constraint.torque_q32: -0.994958
  constraint.torque_q41: -0.998571
  constraint.torque_q42: -0.991792
  constraint.normal_force: -0.69981
  constraint.friction+: -0.271815
  constraint.friction-: -0.425417
  constraint.clearance: -1.20483e-06
  constraint.clearance_mid: -2.70139
  constraint.swing_descent: -3.80308
  constraint.impact_friction+: -0.816475
  constraint.impact_friction-: -0.3505
  constraint.liftoff: -0.266874
