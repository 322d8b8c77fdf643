format: rcbf-gait-1
model:
  file: models/rabbit.yaml
  load_mass: 5
  load_position: 0.23999999999999999
  rotor_inertia: false
  femur_length: 0.40000000000000002
  tibia_length: 0.40000000000000002
phase:
  theta_plus: -0.33801270969444108
  theta_minus: 0.36775063689362697
bezier:
  degree: 5
  coefficients:
    q31: [-0.80884755734515257, -0.89062469834984948, -0.44539993531096911, 0.19729332271604369, -0.10690724129777877, 0.03762486094142975]
    q32: [0.03762486094142975, -0.054063846569351037, -0.29542410428687038, -0.083610338606100204, -1.1167380534196802, -0.80884755734515257]
    q41: [0.2958263079390886, 0.44495118599387529, 0, 1.3234889800848443e-21, 0, 0.014408164542060068]
    q42: [0.014408164542060068, 0.14222936670329103, 1.3980240694423891, 0.64684330373309795, 1.1857492277542172, 0.2958263079390886]
properties:
  dtheta_plus: 0.93669664973598799
  step_length: 0.54999999999999993
  step_duration: 1.054071401445315
  speed: 0.52178628435023888
  max_abs_torque: 45.093377967693627
  min_normal_force_mg: 0.49011567399346584
  max_friction_ratio: 0.49999997064261126
  swing_clearance_mid: 0.11203005639392588
  cost_of_transport: 0.14137511349420623
  torque_cost: 558.57812068043279
  zero_dynamics_eigenvalue: 0.535701955287747
  impact_friction_ratio: 0.46773571454388757
  liftoff_velocity: 0.42318149291291196
provenance:
  command: rcbf gait library --clearance-floor 0.06 --descent-rate 0.1 --speed-min 0.3 --friction 0.5 --torso-max 0.6 --reach-r1 0.5 --step-first 0.3 --step-spacing 0.05 --step-count 8 --max-seconds 60 --height-min -0.2 --height-max 0.2 --height-spacing 0.05 --out gaits/heights_grid --loads 0,5,10,15,20 (load 5 kg) (step 0.55 m, degree 5, started from rabbit_0.50.yaml)
  rcbf_version: 0.1.0
  git: 1323ce1-dirty
  date: 2026-12-22T11:14:11Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 558.577
  max_constraint_violation: 1.07214e-06
  feasible: true
  evaluations: 2142
  seconds: 0.331929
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
  constraint.periodicity: -1.07214e-06
  constraint.eigenvalue: -0.364298
  constraint.phase_velocity: -3.97841
  constraint.torque_q31: -0.952993
  constraint.torque_q32: -0.909626
  constraint.torque_q41: -0.995323
  constraint.torque_q42: -0.982338
  constraint.normal_force: -0.290115
  constraint.friction+: 8.78512e-08
  constraint.friction-: -0.307656
  constraint.torso: -0.367315
  constraint.reach: -0.4
  constraint.clearance: -0.0327252
  constraint.clearance_mid: -1.2406
  constraint.swing_descent: -2.6403
  constraint.impact_friction+: -0.876586
  constraint.impact_friction-: -0.0292254
  constraint.liftoff: -0.271808
  constraint.speed_min: -0.739297
