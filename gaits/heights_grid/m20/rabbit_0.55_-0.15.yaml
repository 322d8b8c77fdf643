format: rcbf-gait-1
model:
  file: models/rabbit.yaml
  load_mass: 20
  load_position: 0.23999999999999999
  rotor_inertia: false
  femur_length: 0.40000000000000002
  tibia_length: 0.40000000000000002
phase:
  theta_plus: -0.1537683809213311
  theta_minus: 0.58957951993778535
bezier:
  degree: 5
  coefficients:
    q31: [-0.12059567041369165, 0.097925339175203546, 0.012464550613388305, 0.28528070072379302, 0.32787149014269529, 0.40048431083429914]
    q32: [0.40048431083429914, 0.27187244479644945, -0.49129187041250422, -0.65079808224862679, -0.48283853538621707, -0.12059567041369165]
    q41: [0.11257407528056612, -0.067013466466796623, 4.5308902322091907e-17, 2.6869060820863857e-17, 0.31988096355459378, 0.55710991450281755]
    q42: [0.55710991450281755, 0.97973637754170029, 1.8, 1.8, 1.2165221893877041, 0.11257407528056612]
properties:
  dtheta_plus: 1.0982955174670781
  step_length: 0.55000000000000004
  step_height: -0.14999999999999999
  step_duration: 0.61699527244709207
  speed: 0.89141687880138998
  max_abs_torque: 33.356869518796159
  min_normal_force_mg: 0.19868497434181392
  max_friction_ratio: 0.35590869220962801
  swing_clearance_mid: 0.23498783650833177
  cost_of_transport: 0.21480126005932268
  torque_cost: 146.49613087575574
  zero_dynamics_eigenvalue: 0.31717864355551362
  impact_friction_ratio: 0.23221381998636215
  liftoff_velocity: 0.77357358912002672
provenance:
  command: rcbf gait library --clearance-floor 0.06 --descent-rate 0.1 --speed-min 0.3 --friction 0.5 --torso-max 0.6 --reach-r1 0.5 --step-first 0.35 --step-spacing 0.05 --step-count 7 --max-seconds 60 --height-min -0.2 --height-max 0.2 --height-spacing 0.05 --out gaits/heights_grid/m20 --fallback gaits/heights_grid/m15 (step 0.55 m, height -0.15 m, degree 5, started from rabbit_0.55_-0.10.yaml)
  rcbf_version: 0.1.0
  git: 62c4aaf-dirty
  date: 2026-12-22T10:59:12Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 146.495
  max_constraint_violation: 8.69086e-06
  feasible: true
  evaluations: 614
  seconds: 0.122715
  nlopt_status: 3
  settings.step_length: 0.55
  settings.step_height: -0.15
  settings.stone_width: 0.05
  settings.corner_clearance: 0.02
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
  constraint.periodicity: -8.69086e-06
  constraint.eigenvalue: -0.582821
  constraint.phase_velocity: -15.9757
  constraint.torque_q31: -0.996917
  constraint.torque_q32: -0.991636
  constraint.torque_q41: -0.990468
  constraint.torque_q42: -0.950547
  constraint.normal_force: 7.26789e-06
  constraint.friction+: -0.0569406
  constraint.friction-: -0.137427
  constraint.torso: -0.8509
  constraint.reach: -0.4
  constraint.clearance: -3.98129e-07
  constraint.corner_previous_front: -0.0790363
  constraint.corner_current_front: -3.74394
  constraint.clearance_mid: -3.69976
  constraint.swing_descent: -4.47517
  constraint.impact_friction+: -0.713236
  constraint.impact_friction-: -0.260846
  constraint.liftoff: -0.30636
  constraint.speed_min: -1.97141
