format: rcbf-gait-1
model:
  file: models/rabbit.yaml
  load_mass: 10
  load_position: 0.23999999999999999
  rotor_inertia: false
  femur_length: 0.40000000000000002
  tibia_length: 0.40000000000000002
phase:
  theta_plus: -0.37052356885034354
  theta_minus: 0.40364401739043371
bezier:
  degree: 5
  coefficients:
    q31: [-0.90337776332015651, -1.0724158128072574, -0.42807857298764485, 0.30817883664504275, -0.14256191105064558, 0.027787770034149561]
    q32: [0.027787770034149561, -0.17882101100914161, 0.1779609599285924, -0.036041512636756125, -1.33770506173347, -0.90337776332015651]
    q41: [0.3282370867783605, 0.48734590410401313, 0, 0, 0.00023262660703947562, 0.014241192551302871]
    q42: [0.014241192551302871, 0.19707708474583827, 0.44181098523700696, 1.3109375137100017, 1.5479106994606131, 0.3282370867783605]
properties:
  dtheta_plus: 0.88237346375272852
  step_length: 0.60000000000000009
  step_duration: 1.1815654941035252
  speed: 0.50780088196061512
  max_abs_torque: 79.398099164654468
  min_normal_force_mg: 0.41353020896979503
  max_friction_ratio: 0.49999998251588273
  swing_clearance_mid: 0.1318379481270347
  cost_of_transport: 0.20785722646216204
  torque_cost: 968.75309927757144
  zero_dynamics_eigenvalue: 0.47158651800304791
  impact_friction_ratio: 0.47869393272756988
  liftoff_velocity: 0.4308843352749635
provenance:
  command: rcbf gait library --clearance-floor 0.06 --descent-rate 0.1 --friction 0.5 --torso-max 0.6 --step-first 0.3 --step-spacing 0.05 --step-count 8 --max-seconds 60 --height-min -0.2 --height-max 0.2 --height-spacing 0.05 --out /tmp/heights_t6 (step 0.6 m, degree 5, started from rabbit_0.55.yaml)
  rcbf_version: 0.1.0
  git: e2a947f-dirty
  date: 2026-12-22T08:27:32Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 968.75
  max_constraint_violation: 2.47772e-06
  feasible: true
  evaluations: 1785
  seconds: 0.459846
  nlopt_status: 3
  settings.step_length: 0.6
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
  constraint.periodicity: -2.47772e-06
  constraint.eigenvalue: -0.428413
  constraint.phase_velocity: -3.10926
  constraint.torque_q31: -0.916896
  constraint.torque_q32: -0.719818
  constraint.torque_q41: -0.996921
  constraint.torque_q42: -0.984698
  constraint.normal_force: -0.213529
  constraint.friction+: 9.82528e-08
  constraint.friction-: -0.351315
  constraint.torso: -0.251615
  constraint.clearance: -0.124285
  constraint.clearance_mid: -1.63676
  constraint.swing_descent: -3.28796
  constraint.impact_friction+: -0.882764
  constraint.impact_friction-: -0.0192177
  constraint.liftoff: -0.253066
