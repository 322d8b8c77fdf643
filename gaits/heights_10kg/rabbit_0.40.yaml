format: rcbf-gait-1
model:
  file: models/rabbit.yaml
  load_mass: 10
  load_position: 0.23999999999999999
  rotor_inertia: false
  femur_length: 0.40000000000000002
  tibia_length: 0.40000000000000002
phase:
  theta_plus: -0.23768804086053288
  theta_minus: 0.26989566946744231
bezier:
  degree: 5
  coefficients:
    q31: [-0.45141733776325288, -0.26388746475876079, -0.10183634545244832, 0.071910673483972301, 0.028610213279291107, 0.16457373250186463]
    q32: [0.16457373250186463, 0.20179485750472928, 0.23352530352512715, -0.75820205988352396, -0.83012495850498547, -0.45141733776325288]
    q41: [0.26209207576537835, 0.098923559449035636, 2.2326200302847255e-18, 0, 1.7671224862092841e-18, 0.045277355891093746]
    q42: [0.045277355891093746, 0.15102574590477291, 0.3446137151474542, 1.8, 1.1509082455313051, 0.26209207576537835]
properties:
  dtheta_plus: 0.92375644761983777
  step_length: 0.40000000000000002
  step_duration: 0.90266811470683128
  speed: 0.44313075147216441
  max_abs_torque: 20.026659260062473
  min_normal_force_mg: 0.8983024972508199
  max_friction_ratio: 0.36451950201162542
  swing_clearance_mid: 0.095490077576820265
  cost_of_transport: 0.14365607445417275
  torque_cost: 193.84112937260514
  zero_dynamics_eigenvalue: 0.67492140047169813
  impact_friction_ratio: 0.36260004629960207
  liftoff_velocity: 0.42256726907133291
provenance:
  command: rcbf gait library --clearance-floor 0.06 --descent-rate 0.1 --friction 0.5 --step-first 0.3 --step-spacing 0.05 --step-count 8 --max-seconds 60 --height-min -0.2 --height-max 0.2 --height-spacing 0.05 --out /tmp/heights_m10f (step 0.4 m, degree 5, started from rabbit_0.45.yaml)
  rcbf_version: 0.1.0
  git: 1920049-dirty
  date: 2026-12-22T08:05:15Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 193.84
  max_constraint_violation: 2.93458e-06
  feasible: true
  evaluations: 734
  seconds: 0.133874
  nlopt_status: 3
  settings.step_length: 0.4
  settings.speed: free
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
  constraint.periodicity: -2.93458e-06
  constraint.eigenvalue: -0.225079
  constraint.phase_velocity: -2.35751
  constraint.torque_q31: -0.982175
  constraint.torque_q32: -0.986166
  constraint.torque_q41: -0.994746
  constraint.torque_q42: -0.99327
  constraint.normal_force: -0.698301
  constraint.friction+: -0.121702
  constraint.friction-: -0.340247
  constraint.clearance: -4.05399e-07
  constraint.clearance_mid: -0.909802
  constraint.swing_descent: -3.36029
  constraint.impact_friction+: -0.810935
  constraint.impact_friction-: -0.129171
  constraint.liftoff: -0.329982
