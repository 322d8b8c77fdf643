format: rcbf-gait-1
model:
  file: models/rabbit.yaml
  load_mass: 10
  load_position: 0.23999999999999999
  rotor_inertia: false
  femur_length: 0.40000000000000002
  tibia_length: 0.40000000000000002
phase:
  theta_plus: -0.27164212095413554
  theta_minus: 0.3010750930458343
bezier:
  degree: 5
  coefficients:
    q31: [-0.54268146421211649, -0.42130007537879699, -0.37783839965090776, 0.28491699102821211, 0.0045155247909066951, 0.14942049568133997]
    q32: [0.14942049568133997, 0.15046733535300208, -0.35846207281663683, 0.091943545965822118, -0.91492218354168653, -0.54268146421211649]
    q41: [0.26415674214796442, 0.16212507467728471, 5.5089910816188561e-07, 0, 2.558039500707987e-19, 0.025387250360991275]
    q42: [0.025387250360991275, 0.12732692557006195, 1.2583817131624249, 0.36871692200344924, 1.1950372817184298, 0.26415674214796442]
properties:
  dtheta_plus: 0.88976622932557248
  step_length: 0.45000000000000001
  step_duration: 1.0679765590198362
  speed: 0.42135756276617103
  max_abs_torque: 40.888742673595488
  min_normal_force_mg: 0.58875327730378257
  max_friction_ratio: 0.49997287177451771
  swing_clearance_mid: 0.075109250587837462
  cost_of_transport: 0.13782689036053608
  torque_cost: 355.93805171124268
  zero_dynamics_eigenvalue: 0.63994371003136352
  impact_friction_ratio: 0.39549484478517888
  liftoff_velocity: 0.4106432699539394
provenance:
  command: rcbf gait library --clearance-floor 0.06 --descent-rate 0.1 --friction 0.5 --step-first 0.3 --step-spacing 0.05 --step-count 8 --max-seconds 60 --height-min -0.2 --height-max 0.2 --height-spacing 0.05 --out /tmp/heights_m10f (step 0.45 m, degree 5, built-in initial guess)
  rcbf_version: 0.1.0
  git: 1920049-dirty
  date: 2026-12-22T08:05:14Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 355.936
  max_constraint_violation: 3.64107e-06
  feasible: true
  evaluations: 4951
  seconds: 1.2342
  nlopt_status: 3
  settings.step_length: 0.45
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
  constraint.periodicity: -3.64107e-06
  constraint.eigenvalue: -0.260056
  constraint.phase_velocity: -2.21658
  constraint.torque_q31: -0.962125
  constraint.torque_q32: -0.925692
  constraint.torque_q41: -0.98809
  constraint.torque_q42: -0.944742
  constraint.normal_force: -0.38875
  constraint.friction+: -1.4587e-05
  constraint.friction-: -0.3153
  constraint.clearance: -1.39227e-07
  constraint.clearance_mid: -0.502185
  constraint.swing_descent: -2.97589
  constraint.impact_friction+: -0.832733
  constraint.impact_friction-: -0.0971808
  constraint.liftoff: -0.310574
