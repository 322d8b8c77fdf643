format: rcbf-gait-1
model:
  file: models/rabbit.yaml
  load_mass: 5
  load_position: 0.23999999999999999
  rotor_inertia: false
  femur_length: 0.40000000000000002
  tibia_length: 0.40000000000000002
phase:
  theta_plus: -0.11913748997814337
  theta_minus: 0.65517329508755529
bezier:
  degree: 5
  coefficients:
    q31: [-0.050284672965029448, 0.17820601892622417, 0.15401807178226137, 0.4081605096176732, 0.3744779439298398, 0.42882611912657853]
    q32: [0.42882611912657853, 0.37124799621474425, -0.30647436523727078, -0.3710278228923079, -0.34552049261097395, -0.050284672965029448]
    q41: [0.141589498371224, -0.049363698691668539, 7.8145196311643736e-17, 0.1825828736172217, 0.51914881834352178, 0.73198948431940547]
    q42: [0.73198948431940547, 1.0097117222466965, 1.8, 1.7999999999999998, 1.2209511959248225, 0.141589498371224]
properties:
  dtheta_plus: 1.1411819997021309
  step_length: 0.55000000000000004
  step_height: -0.20000000000000001
  step_duration: 0.57999767231785415
  speed: 0.94827966774767569
  max_abs_torque: 36.358694651358746
  min_normal_force_mg: 0.19873863836982311
  max_friction_ratio: 0.33556618654231424
  swing_clearance_mid: 0.24731579074658477
  cost_of_transport: 0.23141697798767463
  torque_cost: 183.45131550738378
  zero_dynamics_eigenvalue: 0.27906761025884652
  impact_friction_ratio: 0.23041871945655543
  liftoff_velocity: 0.72597822455835659
provenance:
  command: rcbf gait library --clearance-floor 0.06 --descent-rate 0.1 --speed-min 0.3 --friction 0.5 --torso-max 0.6 --reach-r1 0.5 --step-first 0.3 --step-spacing 0.05 --step-count 8 --max-seconds 60 --height-min -0.2 --height-max 0.2 --height-spacing 0.05 --out gaits/heights_grid --loads 0,5,10,15,20 (load 5 kg) (step 0.55 m, height -0.2 m, degree 5, started from rabbit_0.55_-0.15.yaml)
  rcbf_version: 0.1.0
  git: 1323ce1-dirty
  date: 2026-12-22T11:14:24Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 183.451
  max_constraint_violation: 5.76776e-06
  feasible: true
  evaluations: 596
  seconds: 0.097533
  nlopt_status: 3
  settings.step_length: 0.55
  settings.step_height: -0.2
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
  constraint.periodicity: -5.76776e-06
  constraint.eigenvalue: -0.620932
  constraint.phase_velocity: -20.3263
  constraint.torque_q31: -0.995402
  constraint.torque_q32: -0.990895
  constraint.torque_q41: -0.992966
  constraint.torque_q42: -0.941246
  constraint.normal_force: 3.5745e-06
  constraint.friction+: -0.0553052
  constraint.friction-: -0.116061
  constraint.torso: -0.767254
  constraint.reach: -0.4
  constraint.clearance: -4.79477e-08
  constraint.corner_previous_front: -0.0284901
  constraint.corner_current_front: -3.73096
  constraint.clearance_mid: -3.94632
  constraint.swing_descent: -5.5364
  constraint.impact_friction+: -0.711768
  constraint.impact_friction-: -0.262698
  constraint.liftoff: -0.261599
  constraint.speed_min: -2.16094
