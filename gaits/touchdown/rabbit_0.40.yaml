format: rcbf-gait-1
model:
  file: models/rabbit.yaml
  load_mass: 0
  rotor_inertia: false
  femur_length: 0.40000000000000002
  tibia_length: 0.40000000000000002
phase:
  theta_plus: -0.25196688486012092
  theta_minus: 0.25503479350120267
bezier:
  degree: 5
  coefficients:
    q31: [-0.46086086699580425, -0.39084830147436062, -0.22700728641391277, 0.200460051328227, 0.00058836748805291613, 0.056120520783690217]
    q32: [0.056120520783690217, 0.038320707274993232, -0.37149672445935095, -0.69089425375090241, -0.65154483142122055, -0.46086086699580425]
    q41: [0.1689295068410919, 0.22456686677362006, 0, 4.7408328178704783e-17, 0, 0.14897008800475006]
    q42: [0.14897008800475006, 0.3579413243910578, 1.3456470033951538, 1.1435238154979561, 0.29051124121147365, 0.1689295068410919]
properties:
  dtheta_plus: 0.895692019596388
  step_length: 0.40000000000000002
  step_duration: 1.0090355518523253
  speed: 0.39641814331091174
  max_abs_torque: 37.852273745467983
  min_normal_force_mg: 0.54875685036716337
  max_friction_ratio: 0.59999995556949492
  swing_clearance_mid: 0.079083784580610939
  cost_of_transport: 0.10213995485444378
  torque_cost: 345.40262726853439
  zero_dynamics_eigenvalue: 0.65729088209055142
  impact_friction_ratio: 0.16548970165600196
  liftoff_velocity: 0.3755698427821817
provenance:
  command: rcbf gait library --clearance-floor 0.06 --descent-rate 0.1 --touchdown-forward 0 --out gaits/touchdown (step 0.4 m, degree 5, started from rabbit_0.45.yaml)
  rcbf_version: 0.1.0
  git: 2431fc5
  date: 2026-12-22T10:09:52Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 345.402
  max_constraint_violation: 1.55535e-06
  feasible: true
  evaluations: 580
  seconds: 0.087834
  nlopt_status: 3
  settings.step_length: 0.4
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
  constraint.periodicity: -1.55535e-06
  constraint.eigenvalue: -0.242709
  constraint.phase_velocity: -1.4086
  constraint.torque_q31: -0.93632
  constraint.torque_q32: -0.985058
  constraint.torque_q41: -0.979406
  constraint.torque_q42: -0.985657
  constraint.normal_force: -0.348756
  constraint.friction+: 8.97111e-07
  constraint.friction-: -0.347131
  constraint.clearance: 1.0321e-09
  constraint.clearance_mid: -0.581676
  constraint.swing_descent: -3.81257
  constraint.touchdown_forward: -5.75735e-09
  constraint.impact_friction+: -0.755218
  constraint.impact_friction-: -0.42868
  constraint.liftoff: -0.318599
