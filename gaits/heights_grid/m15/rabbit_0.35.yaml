format: rcbf-gait-1
model:
  file: models/rabbit.yaml
  load_mass: 15
  load_position: 0.23999999999999999
  rotor_inertia: false
  femur_length: 0.40000000000000002
  tibia_length: 0.40000000000000002
phase:
  theta_plus: -0.20401261144622085
  theta_minus: 0.23912940044120484
bezier:
  degree: 5
  coefficients:
    q31: [-0.36476122052594451, -0.12559011333869566, -0.021276624902017802, 0.042776339482437066, 0.057943218862457194, 0.16977630662297735]
    q32: [0.16977630662297735, 0.19808584441556867, -0.14687831039368821, -0.81422419135732116, -0.78652158182524312, -0.36476122052594451]
    q41: [0.26397328313668089, 0.0094503648428296838, 6.1633025704631712e-17, 0, 2.1487519006082318e-16, 0.081182252613688582]
    q42: [0.081182252613688582, 0.21911770606323128, 1.4623610762222177, 1.8, 1.2421808935182683, 0.26397328313668089]
properties:
  dtheta_plus: 0.87798469351876163
  step_length: 0.34999999999999992
  step_duration: 0.85250006019280578
  speed: 0.41055715576236101
  max_abs_torque: 20.516685221797317
  min_normal_force_mg: 0.94789930328011862
  max_friction_ratio: 0.31424987542728883
  swing_clearance_mid: 0.17358455509638854
  cost_of_transport: 0.17547486519184788
  torque_cost: 162.94136721363461
  zero_dynamics_eigenvalue: 0.70485406770032666
  impact_friction_ratio: 0.31570623178528262
  liftoff_velocity: 0.43137693997509358
provenance:
  command: rcbf gait library --clearance-floor 0.06 --descent-rate 0.1 --speed-min 0.3 --friction 0.5 --torso-max 0.6 --reach-r1 0.5 --step-first 0.3 --step-spacing 0.05 --step-count 8 --max-seconds 60 --height-min -0.2 --height-max 0.2 --height-spacing 0.05 --out gaits/heights_grid --loads 0,5,10,15,20 (load 15 kg) (step 0.35 m, degree 5, started from rabbit_0.40.yaml)
  rcbf_version: 0.1.0
  git: 1323ce1-dirty
  date: 2026-12-22T11:14:31Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 162.941
  max_constraint_violation: 2.95796e-06
  feasible: true
  evaluations: 581
  seconds: 0.0880518
  nlopt_status: 3
  settings.step_length: 0.35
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
  constraint.periodicity: -2.95796e-06
  constraint.eigenvalue: -0.195146
  constraint.phase_velocity: -1.97331
  constraint.torque_q31: -0.990205
  constraint.torque_q32: -0.993905
  constraint.torque_q41: -0.997625
  constraint.torque_q42: -0.981292
  constraint.normal_force: -0.747895
  constraint.friction+: -0.19785
  constraint.friction-: -0.354497
  constraint.torso: -0.913914
  constraint.reach: -0.4
  constraint.clearance: -3.72022e-07
  constraint.clearance_mid: -2.47169
  constraint.swing_descent: -4.35002
  constraint.impact_friction+: -0.777862
  constraint.impact_friction-: -0.175744
  constraint.liftoff: -0.363147
  constraint.speed_min: -0.368542
