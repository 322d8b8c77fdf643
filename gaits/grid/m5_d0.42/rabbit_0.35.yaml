format: rcbf-gait-1
model:
  file: models/rabbit.yaml
  load_mass: 5
  load_position: 0.41999999999999998
  rotor_inertia: false
  femur_length: 0.40000000000000002
  tibia_length: 0.40000000000000002
phase:
  theta_plus: -0.20180846091498614
  theta_minus: 0.24170179263569083
bezier:
  degree: 5
  coefficients:
    q31: [-0.37106434197740995, -0.15098060787897888, -0.043604155262209392, 0.057846904092151194, 0.080128808784153224, 0.16675889994116727]
    q32: [0.16675889994116727, 0.18091621677544342, -0.15128871098172925, -0.78730889577951191, -0.73429657232150525, -0.37106434197740995]
    q41: [0.28435944252379713, 0.05350113450053684, 2.3004530859305013e-16, 3.2114895068628398e-16, 1.6296807035640915e-15, 0.095733465787996644]
    q42: [0.095733465787996644, 0.24687407605638756, 1.3321537587956527, 1.8, 1.1690631877933502, 0.28435944252379713]
properties:
  dtheta_plus: 0.89234149567611387
  step_length: 0.34999999999999998
  step_duration: 0.80654180480258886
  speed: 0.43395146775518578
  max_abs_torque: 14.804796350102015
  min_normal_force_mg: 0.78590088843625816
  max_friction_ratio: 0.33931698390120718
  swing_clearance_mid: 0.16149464965323729
  cost_of_transport: 0.14693548684209856
  torque_cost: 129.32703463086685
  zero_dynamics_eigenvalue: 0.68832901386665168
  impact_friction_ratio: 0.35056950689071698
  liftoff_velocity: 0.44081827425151282
provenance:
  command: rcbf gait grid --clearance-floor 0.06 --descent-rate 0.1 --out gaits/grid (load 5 kg at 0.42 m) (step 0.35 m, degree 5, started from the neighbouring load's rabbit_0.35.yaml)
  rcbf_version: 0.1.0
  git: ac2c052-dirty
  date: 2026-12-17T05:56:48Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 129.326
  max_constraint_violation: 3.39436e-06
  feasible: true
  evaluations: 536
  seconds: 0.263854
  nlopt_status: 3
  settings.step_length: 0.35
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
  constraint.periodicity: -3.39436e-06
  constraint.eigenvalue: -0.211671
  constraint.phase_velocity: -2.54377
  constraint.torque_q31: -0.990748
  constraint.torque_q32: -0.995621
  constraint.torque_q41: -0.99707
  constraint.torque_q42: -0.990259
  constraint.normal_force: -0.585898
  constraint.friction+: -0.216862
  constraint.friction-: -0.375234
  constraint.clearance: -4.22254e-07
  constraint.clearance_mid: -2.22989
  constraint.swing_descent: -4.41634
  constraint.impact_friction+: -0.897044
  constraint.impact_friction-: -0.235385
  constraint.liftoff: -0.371013
