format: rcbf-gait-1
model:
  file: models/rabbit.yaml
  load_mass: 0
  rotor_inertia: false
  femur_length: 0.40000000000000002
  tibia_length: 0.40000000000000002
phase:
  theta_plus: -0.40819919363004864
  theta_minus: 0.43344976762772858
bezier:
  degree: 5
  coefficients:
    q31: [-0.79162721257864921, -1.8291682139297269, -0.59127562707594405, 1.1839712915560474, 0.43960682903229931, 0.19975657129276486]
    q32: [0.19975657129276486, -0.62981545186130905, -0.89357464081612359, -0.43726775712035237, -0.64283299851057574, -0.79162721257864921]
    q41: [0.30012601944929956, 0.8917582050574635, 0, 5.0754044792888225e-16, 0, 0.0006563742220259452]
    q42: [0.0006563742220259452, 0.1478188004535512, 1.7318646771015445, 1.6573651444924773, 0.47044422026654675, 0.30012601944929956]
properties:
  dtheta_plus: 0.65333495074118275
  step_length: 0.65000000000000002
  step_duration: 1.3690831755345472
  speed: 0.47477027810688927
  max_abs_torque: 49.311202700037846
  min_normal_force_mg: 0.66328266343617659
  max_friction_ratio: 0.47219486768735097
  swing_clearance_mid: 0.1309675007421256
  cost_of_transport: 0.24475592619603243
  torque_cost: 1531.3848800467349
  zero_dynamics_eigenvalue: 0.51980275110812157
  impact_friction_ratio: 0.25176681814945734
  liftoff_velocity: 0.28009523675545611
provenance:
  command: rcbf gait library --clearance-floor 0.06 --descent-rate 0.1 --speed-min 0.3 --friction 0.5 --torso-max 0.6 --reach-r1 0.5 --touchdown-forward 0 --contact-pull-mass 200 --step-first 0.3 --step-spacing 0.05 --step-count 8 --max-seconds 60 --height-min -0.2 --height-max 0.2 --height-spacing 0.05 --out gaits/heights_grid_pull --loads 0,5,10,15,20 (load 0 kg) (step 0.65 m, degree 5, started from rabbit_0.60.yaml)
  rcbf_version: 0.1.0
  git: 36f80cc-dirty
  date: 2026-12-22T13:43:16Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 1531.37
  max_constraint_violation: 9.54635e-06
  feasible: true
  evaluations: 2937
  seconds: 0.723789
  nlopt_status: 3
  settings.step_length: 0.65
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
  constraint.periodicity: -5.37055e-06
  constraint.eigenvalue: -0.380197
  constraint.phase_velocity: -3.90934
  constraint.torque_q31: -0.892152
  constraint.torque_q32: -0.994221
  constraint.torque_q41: -0.990078
  constraint.torque_q42: -0.998868
  constraint.normal_force: -0.463282
  constraint.friction+: -0.018442
  constraint.friction-: -0.273456
  constraint.torso: 1.06583e-06
  constraint.contact_pull: 9.54635e-06
  constraint.reach: -0.4
  constraint.clearance: -0.0815382
  constraint.clearance_mid: -1.61935
  constraint.swing_descent: -6.15923
  constraint.touchdown_forward: -1.22699e-06
  constraint.impact_friction+: -0.729017
  constraint.impact_friction-: -0.240721
  constraint.liftoff: -0.233903
  constraint.speed_min: -0.582797
