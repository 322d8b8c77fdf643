format: rcbf-gait-1
model:
  file: models/rabbit.yaml
  load_mass: 0
  rotor_inertia: false
  femur_length: 0.40000000000000002
  tibia_length: 0.40000000000000002
phase:
  theta_plus: -0.14675114024293717
  theta_minus: 0.45049351483551042
bezier:
  degree: 5
  coefficients:
    q31: [-0.14090410796194583, 0.073119858638212215, 0.15898925473882711, 0.23044574545034918, 0.23096450473953883, 0.23645434404009227]
    q32: [0.23645434404009227, 0.13432685889745188, -0.26186647224754311, -0.69055009821896429, -0.40118231969161977, -0.14090410796194583]
    q41: [0.14897202057349121, -0.03067663712752694, 6.5322122101067574e-19, 0, 0.31368952357381102, 0.58874442672631022]
    q42: [0.58874442672631022, 0.98006669803381619, 1.8, 1.8, 0.94921183567681933, 0.14897202057349121]
properties:
  dtheta_plus: 1.0227025337763869
  step_length: 0.4499999999999999
  step_height: -0.10000000000000001
  step_duration: 0.59518797215261054
  speed: 0.75606366568949512
  max_abs_torque: 12.280580733414698
  min_normal_force_mg: 0.19855864777186821
  max_friction_ratio: 0.44639145300063898
  swing_clearance_mid: 0.22459894211686124
  cost_of_transport: 0.13281276119563595
  torque_cost: 66.851006225835249
  zero_dynamics_eigenvalue: 0.35523038889487968
  impact_friction_ratio: 0.27007591937544329
  liftoff_velocity: 0.76803102743274876
provenance:
  command: rcbf gait library --clearance-floor 0.06 --descent-rate 0.1 --speed-min 0.3 --friction 0.5 --torso-max 0.6 --reach-r1 0.5 --step-first 0.3 --step-spacing 0.05 --step-count 8 --max-seconds 60 --height-min -0.2 --height-max 0.2 --height-spacing 0.05 --out gaits/heights_grid --loads 0,5,10,15,20 (load 0 kg) (step 0.45 m, height -0.1 m, degree 5, started from rabbit_0.45_-0.05.yaml)
  rcbf_version: 0.1.0
  git: 1323ce1-dirty
  date: 2026-12-22T11:15:01Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 66.8508
  max_constraint_violation: 5.26162e-06
  feasible: true
  evaluations: 595
  seconds: 0.0956904
  nlopt_status: 3
  settings.step_length: 0.45
  settings.step_height: -0.1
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
  constraint.periodicity: -5.26162e-06
  constraint.eigenvalue: -0.54477
  constraint.phase_velocity: -12.651
  constraint.torque_q31: -0.998127
  constraint.torque_q32: -0.993297
  constraint.torque_q41: -0.999207
  constraint.torque_q42: -0.99382
  constraint.normal_force: 4.96442e-06
  constraint.friction+: -0.0132236
  constraint.friction-: -0.164387
  constraint.torso: -0.865146
  constraint.reach: -0.4
  constraint.clearance: -3.48275e-07
  constraint.corner_previous_front: -0.278521
  constraint.corner_current_front: -3.16772
  constraint.clearance_mid: -3.49198
  constraint.swing_descent: -5.11612
  constraint.impact_friction+: -0.743439
  constraint.impact_friction-: -0.221971
  constraint.liftoff: -0.379321
  constraint.speed_min: -1.52022
