format: rcbf-gait-1
model:
  file: models/rabbit.yaml
  load_mass: 20
  load_position: 0.23999999999999999
  rotor_inertia: false
  femur_length: 0.40000000000000002
  tibia_length: 0.40000000000000002
phase:
  theta_plus: -0.23262257875833214
  theta_minus: 0.46538639450862562
bezier:
  degree: 5
  coefficients:
    q31: [-0.11663939939278634, -0.22764621023602211, -0.054783670051666157, 0.38234809662648211, 0.11084360811123187, 0.092152634159064162]
    q32: [0.092152634159064162, -0.16621722015185414, -0.8822753037111728, -0.52352663640878982, -0.18702450437290072, -0.11663939939278634]
    q41: [0.015547960349434491, -0.061670402910699917, 0, 0.32710345937904167, 0.79162390378705472, 0.99398183977964893]
    q42: [0.99398183977964893, 1.1640796392916546, 1.8, 0.81608643937411962, 1.022078000425931e-19, 0.015547960349434491]
properties:
  dtheta_plus: 0.58883659946096867
  step_length: 0.49999999999999989
  step_height: -0.14999999999999999
  step_duration: 1.4579834698966365
  speed: 0.34293941620301588
  max_abs_torque: 84.618506058263378
  min_normal_force_mg: 1.1714307075601826
  max_friction_ratio: 0.47691354202739572
  swing_clearance_mid: 0.094188762237680912
  cost_of_transport: 0.42122387939295297
  torque_cost: 4082.5365527426825
  zero_dynamics_eigenvalue: 0.43133095657954673
  impact_friction_ratio: 0.19948114811684106
  liftoff_velocity: 0.38612815854262894
provenance:
  command: rcbf gait library --clearance-floor 0.06 --descent-rate 0.1 --speed-min 0.3 --friction 0.5 --torso-max 0.6 --reach-r1 0.5 --touchdown-forward 0 --contact-pull-mass 200 --step-first 0.3 --step-spacing 0.05 --step-count 8 --max-seconds 60 --height-min -0.2 --height-max 0.2 --height-spacing 0.05 --out gaits/heights_grid_pull --loads 0,5,10,15,20 (load 20 kg) (step 0.5 m, height -0.15 m, degree 5, started from rabbit_0.50_-0.10.yaml)
  rcbf_version: 0.1.0
  git: 36f80cc-dirty
  date: 2026-12-22T13:44:11Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 4082.54
  max_constraint_violation: 1.39149e-06
  feasible: true
  evaluations: 1921
  seconds: 0.308121
  nlopt_status: 3
  settings.step_length: 0.5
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
  constraint.periodicity: 2.19533e-07
  constraint.eigenvalue: -0.468669
  constraint.phase_velocity: -2.39961e-05
  constraint.torque_q31: -0.870634
  constraint.torque_q32: -0.977453
  constraint.torque_q41: -0.681765
  constraint.torque_q42: -0.995359
  constraint.normal_force: -0.972022
  constraint.friction+: -0.0274248
  constraint.friction-: -0.5459
  constraint.torso: -0.692228
  constraint.contact_pull: 8.23679e-07
  constraint.reach: -0.195129
  constraint.clearance: 1.39149e-06
  constraint.corner_previous_front: -1.51936e-07
  constraint.corner_current_front: -2.11181
  constraint.clearance_mid: -0.883775
  constraint.swing_descent: -6.40989
  constraint.touchdown_forward: -2.50002
  constraint.impact_friction+: -0.685966
  constraint.impact_friction-: -0.294712
  constraint.liftoff: -0.238342
  constraint.speed_min: -0.143129
