format: rcbf-gait-1
model:
  file: models/rabbit.yaml
  load_mass: 20
  load_position: 0.23999999999999999
  rotor_inertia: false
  femur_length: 0.40000000000000002
  tibia_length: 0.40000000000000002
phase:
  theta_plus: -0.38358293938304638
  theta_minus: 0.38553640657860599
bezier:
  degree: 5
  coefficients:
    q31: [-0.68414961425483511, -1.1835222099730083, -0.067282853885219415, 0.2566033919316888, -0.0059178769571310618, 0.12096001551270602]
    q32: [0.12096001551270602, -0.22967084395700088, 0.22224054837470469, -0.89837481991539203, -0.77438621334498348, -0.68414961425483511]
    q41: [0.079911834099116272, 0.60900305969790758, 0, 1.3552527156068805e-20, 1.3213713977167085e-19, 0.0079312664873387676]
    q42: [0.0079312664873387676, 0.1907099114224485, 1.64200452721124, 1.5095503255882434, 0, 0.079911834099116272]
properties:
  dtheta_plus: 0.72809085594543876
  step_length: 0.60000000000000009
  step_duration: 1.470776752545407
  speed: 0.40794770447765588
  max_abs_torque: 64.585913951331776
  min_normal_force_mg: 1.0080421822162124
  max_friction_ratio: 0.4760213343606951
  swing_clearance_mid: 0.11706420742734464
  cost_of_transport: 0.19722804514782311
  torque_cost: 1855.7791489717704
  zero_dynamics_eigenvalue: 0.55471951730430624
  impact_friction_ratio: 0.33858126455442406
  liftoff_velocity: 0.36625380912340905
provenance:
  command: rcbf gait library --clearance-floor 0.06 --descent-rate 0.1 --speed-min 0.3 --friction 0.5 --torso-max 0.6 --reach-r1 0.5 --touchdown-forward 0 --contact-pull-mass 200 --step-first 0.3 --step-spacing 0.05 --step-count 8 --max-seconds 60 --height-min -0.2 --height-max 0.2 --height-spacing 0.05 --out gaits/heights_grid_pull --loads 0,5,10,15,20 (load 20 kg) (step 0.6 m, degree 5, started from rabbit_0.55.yaml)
  rcbf_version: 0.1.0
  git: 36f80cc-dirty
  date: 2026-12-22T13:43:54Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 1855.77
  max_constraint_violation: 6.39452e-06
  feasible: true
  evaluations: 2449
  seconds: 0.587227
  nlopt_status: 3
  settings.step_length: 0.6
  settings.speed: free
  settings.reach_R1: 0.5
  settings.speed_min: 0.3
  settings.contact_pull_mass: 200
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
  constraint.periodicity: -2.84165e-06
  constraint.eigenvalue: -0.34528
  constraint.phase_velocity: -0.44114
  constraint.torque_q31: -0.815544
  constraint.torque_q32: -0.987769
  constraint.torque_q41: -0.986525
  constraint.torque_q42: -0.974394
  constraint.normal_force: -0.808041
  constraint.friction+: -0.024171
  constraint.friction-: -0.383088
  constraint.torso: -0.386449
  constraint.contact_pull: 6.39452e-06
  constraint.reach: -0.4
  constraint.clearance: -0.0711533
  constraint.clearance_mid: -1.34128
  constraint.swing_descent: -4.91112
  constraint.touchdown_forward: -5.14276e-07
  constraint.impact_friction+: -0.794289
  constraint.impact_friction-: -0.152893
  constraint.liftoff: -0.250763
  constraint.speed_min: -0.359883
