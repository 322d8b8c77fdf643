format: rcbf-gait-1
model:
  file: models/rabbit.yaml
  load_mass: 10
  load_position: 0.20999999999999999
  rotor_inertia: false
  femur_length: 0.40000000000000002
  tibia_length: 0.40000000000000002
phase:
  theta_plus: -0.33827679086248752
  theta_minus: 0.36745617781744078
bezier:
  degree: 5
  coefficients:
    q31: [-0.78481035645197494, -0.79726543755368684, -0.26547907157699879, 0.11961701687712707, -0.12487293506629506, 0.054935210819952507]
    q32: [0.054935210819952507, -0.023030203126984353, 0.46396278590130302, -0.72516581799041779, -1.2094329368430565, -0.78481035645197494]
    q41: [0.2938187876234587, 0.36632537410333821, 2.8228275950269804e-17, 9.0004816049034176e-20, 3.7143474063142602e-17, 0.025793590439460393]
    q42: [0.025793590439460393, 0.18184775755797367, 0, 1.8, 1.2934192141358363, 0.2938187876234587]
properties:
  dtheta_plus: 0.95725202345253757
  step_length: 0.55000000000000004
  step_duration: 1.0887011614781577
  speed: 0.50518913679971722
  max_abs_torque: 39.894764317938673
  min_normal_force_mg: 0.60336012493956093
  max_friction_ratio: 0.599976341004965
  swing_clearance_mid: 0.095525399231766672
  cost_of_transport: 0.1737741573198848
  torque_cost: 615.92727384140528
  zero_dynamics_eigenvalue: 0.52015375106779993
  impact_friction_ratio: 0.41539895516861503
  liftoff_velocity: 0.45816196948244503
provenance:
  command: rcbf gait grid --clearance-floor 0.06 --descent-rate 0.1 --out gaits/grid (load 10 kg at 0.21 m) (step 0.55 m, degree 5, started from the neighbouring load's rabbit_0.55.yaml)
  rcbf_version: 0.1.0
  git: ac2c052-dirty
  date: 2026-12-17T05:56:43Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 615.924
  max_constraint_violation: 3.66886e-06
  feasible: true
  evaluations: 478
  seconds: 0.201251
  nlopt_status: 3
  settings.step_length: 0.55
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
  constraint.periodicity: -3.66886e-06
  constraint.eigenvalue: -0.379846
  constraint.phase_velocity: -2.72121
  constraint.torque_q31: -0.943387
  constraint.torque_q32: -0.929262
  constraint.torque_q41: -0.98465
  constraint.torque_q42: -0.993528
  constraint.normal_force: -0.403358
  constraint.friction+: -1.34299e-05
  constraint.friction-: -0.480537
  constraint.clearance: -0.0959794
  constraint.clearance_mid: -0.910508
  constraint.swing_descent: -3.43603
  constraint.impact_friction+: -0.937713
  constraint.impact_friction-: -0.170478
  constraint.liftoff: -0.277551
