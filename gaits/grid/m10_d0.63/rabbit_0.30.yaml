format: rcbf-gait-1
model:
  file: models/rabbit.yaml
  load_mass: 10
  load_position: 0.63
  rotor_inertia: false
  femur_length: 0.40000000000000002
  tibia_length: 0.40000000000000002
phase:
  theta_plus: -0.17166523772918807
  theta_minus: 0.20792225295436007
bezier:
  degree: 5
  coefficients:
    q31: [-0.31408424292428411, -0.080218961630218355, 0.0063566174434048928, 0.0056780767613591942, 0.086732602011603113, 0.13001379438449207]
    q32: [0.13001379438449207, 0.10760213823459756, -0.35182649190317417, -0.88502822166241868, -0.68414444403953667, -0.31408424292428411]
    q41: [0.27956614986273415, 0.0089761337895345461, 1.0979250623255113e-16, 2.3406368870917406e-16, 2.4790070527063966e-19, 0.1505450566122781]
    q42: [0.1505450566122781, 0.36749682956416141, 1.7999999999999996, 1.8, 1.1601427064324736, 0.27956614986273415]
properties:
  dtheta_plus: 0.82330873674122851
  step_length: 0.30000000000000004
  step_duration: 0.76767440765299144
  speed: 0.39079067506912091
  max_abs_torque: 17.149424329658771
  min_normal_force_mg: 0.75039373067084492
  max_friction_ratio: 0.31047506256106006
  swing_clearance_mid: 0.19672693397384824
  cost_of_transport: 0.18385835616445292
  torque_cost: 130.67130439698275
  zero_dynamics_eigenvalue: 0.70766854990685224
  impact_friction_ratio: 0.28318323380637206
  liftoff_velocity: 0.45504693775354932
provenance:
  command: rcbf gait grid --clearance-floor 0.06 --descent-rate 0.1 --out gaits/grid (load 10 kg at 0.63 m) (step 0.3 m, degree 5, started from the neighbouring load's rabbit_0.30.yaml)
  rcbf_version: 0.1.0
  git: ac2c052-dirty
  date: 2026-12-17T05:56:59Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 130.67
  max_constraint_violation: 5.81308e-06
  feasible: true
  evaluations: 561
  seconds: 0.278383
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
  constraint.periodicity: -5.81308e-06
  constraint.eigenvalue: -0.192331
  constraint.phase_velocity: -1.78081
  constraint.torque_q31: -0.995361
  constraint.torque_q32: -0.997046
  constraint.torque_q41: -0.99807
  constraint.torque_q42: -0.986929
  constraint.normal_force: -0.550384
  constraint.friction+: -0.256343
  constraint.friction-: -0.405165
  constraint.clearance: -4.22098e-07
  constraint.clearance_mid: -2.93454
  constraint.swing_descent: -5.58788
  constraint.impact_friction+: -0.849768
  constraint.impact_friction-: -0.30483
  constraint.liftoff: -0.403573
