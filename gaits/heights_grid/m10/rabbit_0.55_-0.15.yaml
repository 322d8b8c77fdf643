format: rcbf-gait-1
model:
  file: models/rabbit.yaml
  load_mass: 10
  load_position: 0.23999999999999999
  rotor_inertia: false
  femur_length: 0.40000000000000002
  tibia_length: 0.40000000000000002
phase:
  theta_plus: -0.15144666945731711
  theta_minus: 0.59168611417501615
bezier:
  degree: 5
  coefficients:
    q31: [-0.12159018400168133, 0.098612585614095152, 0.09748035004138024, 0.32370828783935968, 0.34686083238574245, 0.41161156892728795]
    q32: [0.41161156892728795, 0.30376600663398406, -0.32014733101805692, -0.59715863726882046, -0.44826288803490105, -0.12159018400168133]
    q41: [0.12830696306617939, -0.045656215003107653, 1.3415546046630024e-18, 1.3911596664682969e-16, 0.31728195832589573, 0.54816902447290738]
    q42: [0.54816902447290738, 0.93720276498435662, 1.8, 1.8, 1.1757941123777464, 0.12830696306617939]
properties:
  dtheta_plus: 1.1452878569203737
  step_length: 0.54999999999999993
  step_height: -0.14999999999999999
  step_duration: 0.59968484855017024
  speed: 0.91714840108051587
  max_abs_torque: 30.033839891599506
  min_normal_force_mg: 0.19819847340912713
  max_friction_ratio: 0.38105465255439375
  swing_clearance_mid: 0.23900380598138501
  cost_of_transport: 0.18700225309516627
  torque_cost: 119.22101052205548
  zero_dynamics_eigenvalue: 0.32088137632046981
  impact_friction_ratio: 0.25319105650850771
  liftoff_velocity: 0.77919588511060456
provenance:
  command: rcbf gait library --clearance-floor 0.06 --descent-rate 0.1 --speed-min 0.3 --friction 0.5 --torso-max 0.6 --step-first 0.3 --step-spacing 0.05 --step-count 8 --max-seconds 60 --height-min -0.2 --height-max 0.2 --height-spacing 0.05 --out gaits/heights_grid/m10 (step 0.55 m, height -0.15 m, degree 5, started from rabbit_0.55_-0.10.yaml)
  rcbf_version: 0.1.0
  git: 5f7d850-dirty
  date: 2026-12-22T10:33:04Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 119.221
  max_constraint_violation: 9.60157e-06
  feasible: true
  evaluations: 563
  seconds: 0.134028
  nlopt_status: 3
  settings.step_length: 0.55
  settings.step_height: -0.15
  settings.stone_width: 0.05
  settings.corner_clearance: 0.02
  settings.speed: free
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
  constraint.periodicity: -9.60157e-06
  constraint.eigenvalue: -0.579119
  constraint.phase_velocity: -18.4774
  constraint.torque_q31: -0.997411
  constraint.torque_q32: -0.995318
  constraint.torque_q41: -0.994419
  constraint.torque_q42: -0.95991
  constraint.normal_force: 6.55957e-06
  constraint.friction+: -0.0335054
  constraint.friction-: -0.142332
  constraint.torso: -0.843317
  constraint.clearance: -4.69646e-07
  constraint.corner_previous_front: -0.106335
  constraint.corner_current_front: -3.61676
  constraint.clearance_mid: -3.78008
  constraint.swing_descent: -4.62526
  constraint.impact_friction+: -0.730151
  constraint.impact_friction-: -0.239259
  constraint.liftoff: -0.309582
  constraint.speed_min: -2.05718
