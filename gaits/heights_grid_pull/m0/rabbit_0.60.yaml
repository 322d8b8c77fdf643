format: rcbf-gait-1
model:
  file: models/rabbit.yaml
  load_mass: 0
  rotor_inertia: false
  femur_length: 0.40000000000000002
  tibia_length: 0.40000000000000002
phase:
  theta_plus: -0.38016290453285406
  theta_minus: 0.39028538060229268
bezier:
  degree: 5
  coefficients:
    q31: [-0.81085236453963661, -1.4420529089914953, -0.51458999057959132, 0.5441735904808146, 0.13808968257700344, 0.046874335050213156]
    q32: [0.046874335050213156, -0.43216089737237273, -0.31730793758321796, -0.84298734605805148, -0.71266295702312676, -0.81085236453963661]
    q41: [0.18120553244567353, 0.65403994441093749, 2.541098841762901e-21, 0, 0, 0.0066487035362675032]
    q42: [0.0066487035362675032, 0.13306803862125244, 1.4352989751656859, 1.7998363266347477, 0.16133901428822439, 0.18120553244567353]
properties:
  dtheta_plus: 0.74529999369806599
  step_length: 0.60000000000000009
  step_duration: 1.2747105453010639
  speed: 0.47069509404449994
  max_abs_torque: 45.128238170303113
  min_normal_force_mg: 0.72917456632866429
  max_friction_ratio: 0.42581544269806471
  swing_clearance_mid: 0.11547388178438056
  cost_of_transport: 0.17371389052639186
  torque_cost: 1096.8054455755901
  zero_dynamics_eigenvalue: 0.54882588160285517
  impact_friction_ratio: 0.27928946315104342
  liftoff_velocity: 0.34009437383180913
provenance:
  command: rcbf gait library --clearance-floor 0.06 --descent-rate 0.1 --speed-min 0.3 --friction 0.5 --torso-max 0.6 --reach-r1 0.5 --touchdown-forward 0 --contact-pull-mass 200 --step-first 0.3 --step-spacing 0.05 --step-count 8 --max-seconds 60 --height-min -0.2 --height-max 0.2 --height-spacing 0.05 --out gaits/heights_grid_pull --loads 0,5,10,15,20 (load 0 kg) (step 0.6 m, degree 5, started from rabbit_0.55.yaml)
  rcbf_version: 0.1.0
  git: 36f80cc-dirty
  date: 2026-12-22T13:43:16Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 1096.8
  max_constraint_violation: 6.84273e-06
  feasible: true
  evaluations: 6292
  seconds: 1.5376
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
  constraint.periodicity: -3.85022e-06
  constraint.eigenvalue: -0.351174
  constraint.phase_velocity: -2.29283
  constraint.torque_q31: -0.91011
  constraint.torque_q32: -0.995588
  constraint.torque_q41: -0.991852
  constraint.torque_q42: -0.991798
  constraint.normal_force: -0.529174
  constraint.friction+: -0.0540931
  constraint.friction-: -0.265267
  constraint.torso: -0.0826544
  constraint.contact_pull: 6.84273e-06
  constraint.reach: -0.4
  constraint.clearance: -0.110801
  constraint.clearance_mid: -1.30948
  constraint.swing_descent: -4.95019
  constraint.touchdown_forward: -7.10445e-07
  constraint.impact_friction+: -0.750566
  constraint.impact_friction-: -0.212575
  constraint.liftoff: -0.273492
  constraint.speed_min: -0.569072
