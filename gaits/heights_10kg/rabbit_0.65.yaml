format: rcbf-gait-1
model:
  file: models/rabbit.yaml
  load_mass: 10
  load_position: 0.23999999999999999
  rotor_inertia: false
  femur_length: 0.40000000000000002
  tibia_length: 0.40000000000000002
phase:
  theta_plus: -0.40601225027176879
  theta_minus: 0.43669441639698131
bezier:
  degree: 5
  coefficients:
    q31: [-1.0452068719789482, -1.3704266401146372, -0.35940460144762681, 0.20413930557625731, -0.22512890516501369, -0.038429856895097869]
    q32: [-0.038429856895097869, -0.31576771691274397, 0.049916247695284528, -0.064297252291624349, -1.4649008995245714, -1.0452068719789482]
    q41: [0.33095000648138778, 0.6607188896207381, 0, 6.5248006718182823e-21, 0.0066069247363520307, 0.0028093096511872797]
    q42: [0.0028093096511872797, 0.18855823303599523, 1.3860547209377643, 0.75713406662142069, 1.4796182234824109, 0.33095000648138778]
properties:
  dtheta_plus: 0.88581191449994612
  step_length: 0.64999999999999991
  step_duration: 1.2198618805756938
  speed: 0.53284721028682613
  max_abs_torque: 79.586525994511689
  min_normal_force_mg: 0.3770110513973472
  max_friction_ratio: 0.49999987107299881
  swing_clearance_mid: 0.15447794934649323
  cost_of_transport: 0.22911281796836122
  torque_cost: 1375.7588158382887
  zero_dynamics_eigenvalue: 0.42015150288774344
  impact_friction_ratio: 0.48934894098502713
  liftoff_velocity: 0.42845453040815284
provenance:
  command: rcbf gait library --clearance-floor 0.06 --descent-rate 0.1 --friction 0.5 --step-first 0.3 --step-spacing 0.05 --step-count 8 --max-seconds 60 --height-min -0.2 --height-max 0.2 --height-spacing 0.05 --out /tmp/heights_m10f (step 0.65 m, degree 5, started from rabbit_0.60.yaml)
  rcbf_version: 0.1.0
  git: 1920049-dirty
  date: 2026-12-22T08:05:17Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 1375.75
  max_constraint_violation: 2.74851e-06
  feasible: true
  evaluations: 1921
  seconds: 0.531619
  nlopt_status: 3
  settings.step_length: 0.65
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
  constraint.periodicity: -2.74851e-06
  constraint.eigenvalue: -0.479848
  constraint.phase_velocity: -3.16217
  constraint.torque_q31: -0.857944
  constraint.torque_q32: -0.718487
  constraint.torque_q41: -0.993981
  constraint.torque_q42: -0.981379
  constraint.normal_force: -0.17701
  constraint.friction+: -5.10922e-08
  constraint.friction-: -0.353269
  constraint.clearance: -0.128348
  constraint.clearance_mid: -2.08956
  constraint.swing_descent: -3.34888
  constraint.impact_friction+: -0.888654
  constraint.impact_friction-: -0.00956701
  constraint.liftoff: -0.232847
