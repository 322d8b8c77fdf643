format: rcbf-gait-1
model:
  file: models/rabbit.yaml
  load_mass: 15
  load_position: 0.23999999999999999
  rotor_inertia: false
  femur_length: 0.40000000000000002
  tibia_length: 0.40000000000000002
phase:
  theta_plus: -0.18971586270703222
  theta_minus: 0.30593997706200893
bezier:
  degree: 5
  coefficients:
    q31: [-0.23650010563001828, -0.13461596128339107, -0.13971201638923911, 0.39033064540672685, -0.24357286170789941, -0.24366439670207446]
    q32: [-0.24366439670207446, -0.33645543971994246, -0.84348838587673625, -0.75477098937869103, -0.59887666345883339, -0.23650010563001828]
    q41: [0.18122774900737468, -0.10221006075170228, 0, 0.34350108854326211, 1.0011154841287957, 1.1868680106895695]
    q42: [1.1868680106895695, 1.2878174373525808, 1.5101191941415166, 1.7927196951657383, 0.77996296997740344, 0.18122774900737468]
properties:
  dtheta_plus: 0.5079894712783396
  step_length: 0.34999999999999998
  step_height: -0.14999999999999999
  step_duration: 1.1666581121614799
  speed: 0.30000219974603465
  max_abs_torque: 83.843760996817409
  min_normal_force_mg: 1.0679408239489889
  max_friction_ratio: 0.44241929356044313
  swing_clearance_mid: 0.17870283570001788
  cost_of_transport: 0.72434105240816904
  torque_cost: 5126.6579281480899
  zero_dynamics_eigenvalue: 0.44689460131183512
  impact_friction_ratio: 0.10678734860570645
  liftoff_velocity: 0.33722610398707337
provenance:
  command: rcbf gait library --clearance-floor 0.06 --descent-rate 0.1 --speed-min 0.3 --friction 0.5 --torso-max 0.6 --reach-r1 0.5 --touchdown-forward 0 --contact-pull-mass 200 --step-first 0.3 --step-spacing 0.05 --step-count 8 --max-seconds 60 --height-min -0.2 --height-max 0.2 --height-spacing 0.05 --out gaits/heights_grid_pull --loads 0,5,10,15,20 (load 15 kg) (step 0.35 m, height -0.15 m, degree 5, started from rabbit_0.35_-0.10.yaml)
  rcbf_version: 0.1.0
  git: 36f80cc-dirty
  date: 2026-12-22T13:42:42Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 5126.66
  max_constraint_violation: 3.23564e-06
  feasible: true
  evaluations: 3721
  seconds: 0.672445
  nlopt_status: 3
  settings.step_length: 0.35
  settings.step_height: -0.15
  settings.stone_width: 0.05
  settings.corner_clearance: 0.02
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
  constraint.periodicity: 1.25546e-06
  constraint.eigenvalue: -0.453105
  constraint.phase_velocity: -0.603686
  constraint.torque_q31: -0.924523
  constraint.torque_q32: -0.964969
  constraint.torque_q41: -0.693409
  constraint.torque_q42: -0.998491
  constraint.normal_force: -0.869858
  constraint.friction+: -0.0669962
  constraint.friction-: -0.560961
  constraint.torso: -0.759771
  constraint.contact_pull: 3.23564e-06
  constraint.reach: -0.4
  constraint.clearance: -2.61303e-07
  constraint.corner_previous_front: -5.62622e-07
  constraint.corner_current_front: -3.35748
  constraint.clearance_mid: -2.57406
  constraint.swing_descent: -8.19244
  constraint.touchdown_forward: 3.20379e-06
  constraint.impact_friction+: -0.603357
  constraint.impact_friction-: -0.39099
  constraint.liftoff: -0.241303
  constraint.speed_min: -1.49848e-06
