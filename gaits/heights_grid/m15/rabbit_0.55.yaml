format: rcbf-gait-1
model:
  file: models/rabbit.yaml
  load_mass: 15
  load_position: 0.23999999999999999
  rotor_inertia: false
  femur_length: 0.40000000000000002
  tibia_length: 0.40000000000000002
phase:
  theta_plus: -0.33800168143903464
  theta_minus: 0.36780142924552511
bezier:
  degree: 5
  coefficients:
    q31: [-0.73291680818921023, -0.76518665608557879, -0.19915858425937941, 0.16357319232016462, -0.075640482649482588, 0.10951886047112383]
    q32: [0.10951886047112383, -0.0070150109378093461, 0.16393354535601021, -0.36900676986263403, -1.207220937737314, -0.73291680818921023]
    q41: [0.29671394033621246, 0.34671638919831171, 7.1468404924581591e-22, 5.6115932755597397e-21, 0, 0.023448824384663728]
    q42: [0.023448824384663728, 0.19465952086260763, 1.0100657580817123, 1.0569549675383654, 1.426132647986299, 0.29671394033621246]
properties:
  dtheta_plus: 0.88055404666663251
  step_length: 0.55000000000000004
  step_duration: 1.1796800501813773
  speed: 0.46622810982981089
  max_abs_torque: 51.631228454800343
  min_normal_force_mg: 0.57668209566635109
  max_friction_ratio: 0.49999997078592839
  swing_clearance_mid: 0.11862826073513799
  cost_of_transport: 0.19366159200119051
  torque_cost: 805.30363972009081
  zero_dynamics_eigenvalue: 0.52636701479352099
  impact_friction_ratio: 0.40944033387538409
  liftoff_velocity: 0.42912836011220312
provenance:
  command: rcbf gait library --clearance-floor 0.06 --descent-rate 0.1 --speed-min 0.3 --friction 0.5 --torso-max 0.6 --reach-r1 0.5 --step-first 0.35 --step-spacing 0.05 --step-count 7 --max-seconds 60 --height-min -0.2 --height-max 0.2 --height-spacing 0.05 --out gaits/heights_grid/m15 --fallback gaits/heights_grid/m10 (step 0.55 m, degree 5, started from rabbit_0.50.yaml)
  rcbf_version: 0.1.0
  git: 62c4aaf-dirty
  date: 2026-12-22T10:58:22Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 805.302
  max_constraint_violation: 1.13532e-06
  feasible: true
  evaluations: 2125
  seconds: 0.334134
  nlopt_status: 3
  settings.step_length: 0.55
  settings.speed: free
  settings.reach_R1: 0.5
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
  constraint.periodicity: -1.13532e-06
  constraint.eigenvalue: -0.373633
  constraint.phase_velocity: -1.94118
  constraint.torque_q31: -0.925571
  constraint.torque_q32: -0.88152
  constraint.torque_q41: -0.994293
  constraint.torque_q42: -0.965894
  constraint.normal_force: -0.376681
  constraint.friction+: 1.52379e-07
  constraint.friction-: -0.414111
  constraint.torso: -0.524072
  constraint.reach: -0.4
  constraint.clearance: -0.115572
  constraint.clearance_mid: -1.37257
  constraint.swing_descent: -3.6305
  constraint.impact_friction+: -0.841627
  constraint.impact_friction-: -0.083807
  constraint.liftoff: -0.264383
  constraint.speed_min: -0.554104
