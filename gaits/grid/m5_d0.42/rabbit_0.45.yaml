format: rcbf-gait-1
model:
  file: models/rabbit.yaml
  load_mass: 5
  load_position: 0.41999999999999998
  rotor_inertia: false
  femur_length: 0.40000000000000002
  tibia_length: 0.40000000000000002
phase:
  theta_plus: -0.26940929321328666
  theta_minus: 0.30379617124189096
bezier:
  degree: 5
  coefficients:
    q31: [-0.54276467745483026, -0.40837853768849919, -0.16545751524648533, 0.072543806834246147, 0.011825334584888592, 0.15320589767270965]
    q32: [0.15320589767270965, 0.17069881926543709, 0.34769041062076428, -0.75930681940683131, -0.90079097619343684, -0.54276467745483026]
    q41: [0.28730381805205973, 0.21157380776875861, 7.0017450043494812e-17, 0, 4.3340168198644009e-19, 0.041773596707335152]
    q42: [0.041773596707335152, 0.16344154467025465, 1.9010925077697909e-20, 1.8, 1.1504346960384544, 0.28730381805205973]
properties:
  dtheta_plus: 0.95511784638050401
  step_length: 0.4499999999999999
  step_duration: 0.93770611607533261
  speed: 0.47989449176616888
  max_abs_torque: 24.686340499508727
  min_normal_force_mg: 0.68206113488062414
  max_friction_ratio: 0.4530033720375205
  swing_clearance_mid: 0.079451214572977547
  cost_of_transport: 0.1401240759715123
  torque_cost: 257.03832178488466
  zero_dynamics_eigenvalue: 0.61880889223475122
  impact_friction_ratio: 0.3967476668531788
  liftoff_velocity: 0.43644139873979693
provenance:
  command: rcbf gait grid --clearance-floor 0.06 --descent-rate 0.1 --out gaits/grid (load 5 kg at 0.42 m) (step 0.45 m, degree 5, started from the neighbouring load's rabbit_0.45.yaml)
  rcbf_version: 0.1.0
  git: ac2c052-dirty
  date: 2026-12-17T05:56:47Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 257.037
  max_constraint_violation: 3.65948e-06
  feasible: true
  evaluations: 599
  seconds: 0.302363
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
  constraint.periodicity: -3.65948e-06
  constraint.eigenvalue: -0.281191
  constraint.phase_velocity: -2.90467
  constraint.torque_q31: -0.972915
  constraint.torque_q32: -0.97889
  constraint.torque_q41: -0.992022
  constraint.torque_q42: -0.995445
  constraint.normal_force: -0.482059
  constraint.friction+: -0.10026
  constraint.friction-: -0.416237
  constraint.clearance: -0.0229629
  constraint.clearance_mid: -0.589024
  constraint.swing_descent: -3.35022
  constraint.impact_friction+: -0.926492
  constraint.impact_friction-: -0.188926
  constraint.liftoff: -0.308617
