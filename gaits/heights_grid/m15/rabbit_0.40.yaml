format: rcbf-gait-1
model:
  file: models/rabbit.yaml
  load_mass: 15
  load_position: 0.23999999999999999
  rotor_inertia: false
  femur_length: 0.40000000000000002
  tibia_length: 0.40000000000000002
phase:
  theta_plus: -0.23884422631975097
  theta_minus: 0.26856260787034891
bezier:
  degree: 5
  coefficients:
    q31: [-0.44238668281811644, -0.2458570545912537, -0.067511966566210752, 0.054743765372728702, 0.020848166143683216, 0.16982496163649008]
    q32: [0.16982496163649008, 0.2118846583016416, 0.3154778330550691, -0.78839461602663907, -0.84915466105009041, -0.44238668281811644]
    q41: [0.251466057954989, 0.07966012550711124, 1.5311198580358278e-17, 8.0778429267594643e-18, 0, 0.0418564374259758]
    q42: [0.0418564374259758, 0.1478483861539209, 0.26654178698745851, 1.8, 1.1702560726715774, 0.251466057954989]
properties:
  dtheta_plus: 0.91410232225930288
  step_length: 0.39999999999999991
  step_duration: 0.93691145425118327
  speed: 0.42693468863575346
  max_abs_torque: 21.201981294878372
  min_normal_force_mg: 0.97945018145253426
  max_friction_ratio: 0.36087100768348673
  swing_clearance_mid: 0.09138119304400677
  cost_of_transport: 0.1576024484970405
  torque_cost: 224.12290232172671
  zero_dynamics_eigenvalue: 0.67890332421531341
  impact_friction_ratio: 0.34487350660854421
  liftoff_velocity: 0.41900245916290213
provenance:
  command: rcbf gait library --clearance-floor 0.06 --descent-rate 0.1 --speed-min 0.3 --friction 0.5 --torso-max 0.6 --reach-r1 0.5 --step-first 0.35 --step-spacing 0.05 --step-count 7 --max-seconds 60 --height-min -0.2 --height-max 0.2 --height-spacing 0.05 --out gaits/heights_grid/m15 --fallback gaits/heights_grid/m10 (step 0.4 m, degree 5, started from rabbit_0.45.yaml)
  rcbf_version: 0.1.0
  git: 62c4aaf-dirty
  date: 2026-12-22T10:58:21Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 224.121
  max_constraint_violation: 3.46606e-06
  feasible: true
  evaluations: 734
  seconds: 0.114443
  nlopt_status: 3
  settings.step_length: 0.4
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
  constraint.periodicity: -3.46606e-06
  constraint.eigenvalue: -0.221097
  constraint.phase_velocity: -1.90364
  constraint.torque_q31: -0.980021
  constraint.torque_q32: -0.983684
  constraint.torque_q41: -0.99455
  constraint.torque_q42: -0.990639
  constraint.normal_force: -0.779448
  constraint.friction+: -0.136269
  constraint.friction-: -0.382181
  constraint.torso: -0.841279
  constraint.reach: -0.4
  constraint.clearance: -3.69216e-07
  constraint.clearance_mid: -0.827624
  constraint.swing_descent: -3.32833
  constraint.impact_friction+: -0.798709
  constraint.impact_friction-: -0.14665
  constraint.liftoff: -0.322927
  constraint.speed_min: -0.423141
