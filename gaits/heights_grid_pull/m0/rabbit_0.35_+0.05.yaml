format: rcbf-gait-1
model:
  file: models/rabbit.yaml
  load_mass: 0
  rotor_inertia: false
  femur_length: 0.40000000000000002
  tibia_length: 0.40000000000000002
phase:
  theta_plus: -0.26646444111554018
  theta_minus: 0.18852116022236645
bezier:
  degree: 5
  coefficients:
    q31: [-0.77721535309860823, -0.73592375538974608, -0.58276183524348313, 0.60569746361716981, -0.031885908761110963, -0.073907352648616947]
    q32: [-0.073907352648616947, -0.27563321617110659, -0.87043521783662758, -1.0578766743359642, -1.386129467782625, -0.77721535309860823]
    q41: [0.62692565572496672, 0.39769176483551955, 0, 8.0923079326062697e-21, 6.2981531839787527e-21, 0.13028085750079726]
    q42: [0.13028085750079726, 0.33220256305426965, 1.8, 1.2728635282508782, 1.6934854199397484, 0.62692565572496672]
properties:
  dtheta_plus: 0.62628469328197678
  step_length: 0.34999999999999992
  step_height: 0.050000000000000003
  step_duration: 1.1535360102414705
  speed: 0.30341488856228616
  max_abs_torque: 37.202787597014684
  min_normal_force_mg: 0.54830895876912111
  max_friction_ratio: 0.34414428454173063
  swing_clearance_mid: 0.17231087263181277
  cost_of_transport: 0.33693755558983846
  torque_cost: 1250.2819035645332
  zero_dynamics_eigenvalue: 0.55793270187775168
  impact_friction_ratio: 0.006446441493299984
  liftoff_velocity: 0.4142180531471365
provenance:
  command: rcbf gait library --clearance-floor 0.06 --descent-rate 0.1 --speed-min 0.3 --friction 0.5 --torso-max 0.6 --reach-r1 0.5 --touchdown-forward 0 --contact-pull-mass 200 --step-first 0.3 --step-spacing 0.05 --step-count 8 --max-seconds 60 --height-min -0.2 --height-max 0.2 --height-spacing 0.05 --out gaits/heights_grid_pull --loads 0,5,10,15,20 (load 0 kg) (step 0.35 m, height 0.05 m, degree 5, started from rabbit_0.35.yaml)
  rcbf_version: 0.1.0
  git: 36f80cc-dirty
  date: 2026-12-22T13:43:21Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 1250.28
  max_constraint_violation: 1.60083e-06
  feasible: true
  evaluations: 5862
  seconds: 1.46066
  nlopt_status: 3
  settings.step_length: 0.35
  settings.step_height: 0.05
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
  constraint.periodicity: -1.38071e-06
  constraint.eigenvalue: -0.342067
  constraint.phase_velocity: -1.21608
  constraint.torque_q31: -0.949918
  constraint.torque_q32: -0.938487
  constraint.torque_q41: -0.975596
  constraint.torque_q42: -0.971113
  constraint.normal_force: -0.348308
  constraint.friction+: -0.0854567
  constraint.friction-: -0.309949
  constraint.torso: -0.524661
  constraint.contact_pull: 1.60083e-06
  constraint.reach: 4.41869e-13
  constraint.clearance: -1.93734e-13
  constraint.corner_current_back: -2.31027
  constraint.corner_target_near: -3.15591
  constraint.clearance_mid: -2.44622
  constraint.swing_descent: -17.9691
  constraint.touchdown_forward: 1.32096e-12
  constraint.impact_friction+: -0.493543
  constraint.impact_friction-: -0.506436
  constraint.liftoff: -0.483382
  constraint.speed_min: -0.011398
