format: rcbf-gait-1
model:
  file: models/rabbit.yaml
  load_mass: 20
  load_position: 0.23999999999999999
  rotor_inertia: false
  femur_length: 0.40000000000000002
  tibia_length: 0.40000000000000002
phase:
  theta_plus: -0.32314023648072321
  theta_minus: 0.22010438485099831
bezier:
  degree: 5
  coefficients:
    q31: [-1.114761458652189, -1.6410652273780739, -0.82858577794406607, 0.19487984293698596, 0.14011024369654163, -0.2101769541809273]
    q32: [-0.2101769541809273, -0.80885858705381319, 1.4999999999999998, -1.4849367141328091, -1.4999985, -1.114761458652189]
    q41: [0.94187959418437883, 1.1108818906652518, 0, 0, 0, 0.21919982790529841]
    q42: [0.21919982790529841, 0.52353609052093275, 1.8, 1.2572230189836853, 1.8, 0.94187959418437883]
properties:
  dtheta_plus: 0.42481456184134114
  step_length: 0.39999999999999991
  step_height: 0.10000000000000001
  step_duration: 1.3333496318476068
  speed: 0.29999633287911487
  max_abs_torque: 119.48873064470263
  min_normal_force_mg: 1.2702964717991538
  max_friction_ratio: 0.3325341133497724
  swing_clearance_mid: 0.27913572817850735
  cost_of_transport: 0.7827808750368993
  torque_cost: 10413.47125636226
  zero_dynamics_eigenvalue: 0.55136732748204964
  impact_friction_ratio: 0.15861665819075935
  liftoff_velocity: 0.1038144496653747
provenance:
  command: rcbf gait library --clearance-floor 0.06 --descent-rate 0.1 --speed-min 0.3 --friction 0.5 --torso-max 0.6 --reach-r1 0.5 --touchdown-forward 0 --contact-pull-mass 200 --step-first 0.3 --step-spacing 0.05 --step-count 8 --max-seconds 60 --height-min -0.2 --height-max 0.2 --height-spacing 0.05 --out gaits/heights_grid_pull --loads 0,5,10,15,20 (load 20 kg) (step 0.4 m, height 0.1 m, degree 5, started from rabbit_0.40_+0.05.yaml)
  rcbf_version: 0.1.0
  git: 36f80cc-dirty
  date: 2026-12-22T13:44:02Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 10413.5
  max_constraint_violation: 8.79891e-06
  feasible: true
  evaluations: 3981
  seconds: 0.641154
  nlopt_status: 3
  settings.step_length: 0.4
  settings.step_height: 0.1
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
  constraint.periodicity: -2.30266e-07
  constraint.eigenvalue: -0.348633
  constraint.phase_velocity: -1.54041
  constraint.torque_q31: -0.793229
  constraint.torque_q32: -0.771161
  constraint.torque_q41: -0.365442
  constraint.torque_q42: -0.968116
  constraint.normal_force: -1.0703
  constraint.friction+: -0.437226
  constraint.friction-: -0.336083
  constraint.torso: -2.09618e-07
  constraint.contact_pull: -0.959264
  constraint.reach: -6.34471e-06
  constraint.clearance: 1.62369e-07
  constraint.corner_current_back: -3.61627
  constraint.corner_target_near: -2.23977
  constraint.clearance_mid: -4.58271
  constraint.swing_descent: -21.5556
  constraint.touchdown_forward: -6.88987
  constraint.impact_friction+: -0.337168
  constraint.impact_friction-: -0.650485
  constraint.liftoff: -0.183611
  constraint.speed_min: 8.79891e-06
