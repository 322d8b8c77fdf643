format: rcbf-gait-1
model:
  file: models/rabbit.yaml
  load_mass: 5
  load_position: 0.23999999999999999
  rotor_inertia: false
  femur_length: 0.40000000000000002
  tibia_length: 0.40000000000000002
phase:
  theta_plus: -0.51378526228960131
  theta_minus: 0.42197423340408957
bezier:
  degree: 5
  coefficients:
    q31: [-1.4669968190980276, -2.0846830145507864, -0.50203753383467409, 0.46101502148571027, -0.16768853191413646, -0.046041122555912861]
    q32: [-0.046041122555912861, 0.0054467268975964336, 1.3121240650288195, -1.5, -1.4767323960747267, -1.4669968190980276]
    q41: [1.2, 1.4568716931615409, 7.6232965252887031e-19, 0, 1.4675285507741518, 0.22960759830315211]
    q42: [0.22960759830315211, -0.9229022186431165, 1.8, 1.7696607202957066, 1.8, 1.2]
properties:
  dtheta_plus: 0.99987098563854093
  step_length: 0.65000000000000002
  step_height: 0.14999999999999999
  step_duration: 1.3935886708877672
  speed: 0.46642170216978451
  max_abs_torque: 147.36726617969236
  min_normal_force_mg: 0.35185719426851858
  max_friction_ratio: 0.5000000208656461
  swing_clearance_mid: 0.19414263733807766
  cost_of_transport: 0.82976090152201243
  torque_cost: 9685.9116850466817
  zero_dynamics_eigenvalue: 0.51701115734568104
  impact_friction_ratio: 0.038933142142212322
  liftoff_velocity: 0.06083010994204828
provenance:
  command: rcbf gait library --clearance-floor 0.06 --descent-rate 0.1 --speed-min 0.3 --friction 0.5 --torso-max 0.6 --step-first 0.3 --step-spacing 0.05 --step-count 8 --max-seconds 60 --height-min -0.2 --height-max 0.2 --height-spacing 0.05 --out gaits/heights_grid/m5 (step 0.65 m, height 0.15 m, degree 5, started from rabbit_0.65_+0.10.yaml)
  rcbf_version: 0.1.0
  git: 5f7d850-dirty
  date: 2026-12-22T10:32:40Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 9685.88
  max_constraint_violation: 1.8629e-06
  feasible: true
  evaluations: 3100
  seconds: 0.779573
  nlopt_status: 3
  settings.step_length: 0.65
  settings.step_height: 0.15
  settings.stone_width: 0.05
  settings.corner_clearance: 0.02
  settings.speed: free
  settings.speed_min: 0.3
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
  constraint.periodicity: -1.8629e-06
  constraint.eigenvalue: -0.382989
  constraint.phase_velocity: -1.03487
  constraint.torque_q31: -0.614388
  constraint.torque_q32: -0.66631
  constraint.torque_q41: -0.0347903
  constraint.torque_q42: -0.91831
  constraint.normal_force: -0.151856
  constraint.friction+: -0.163506
  constraint.friction-: 1.49015e-06
  constraint.torso: -9.85029e-08
  constraint.clearance: 2.30771e-08
  constraint.corner_current_back: -3.36982
  constraint.corner_target_near: -1.2291
  constraint.clearance_mid: -2.88285
  constraint.swing_descent: -12.6311
  constraint.impact_friction+: -0.460718
  constraint.impact_friction-: -0.538525
  constraint.liftoff: -0.0647555
  constraint.speed_min: -0.554801
