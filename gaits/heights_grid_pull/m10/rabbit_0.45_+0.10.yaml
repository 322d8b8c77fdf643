format: rcbf-gait-1
model:
  file: models/rabbit.yaml
  load_mass: 10
  load_position: 0.23999999999999999
  rotor_inertia: false
  femur_length: 0.40000000000000002
  tibia_length: 0.40000000000000002
phase:
  theta_plus: -0.34947783867708249
  theta_minus: 0.26196156209465016
bezier:
  degree: 5
  coefficients:
    q31: [-1.1557604530516912, -1.7217983692456809, -0.73670113960407746, 0.33367478611618495, 0.18865443037721258, -0.1688940861830687]
    q32: [-0.1688940861830687, -0.78115007838509154, 1.0749052738566669, -1.4998481805683475, -1.5, -1.1557604530516912]
    q41: [0.94662594547111589, 1.1439841767094265, 5.5908409683520094e-18, 6.8752499658329084e-16, 0, 0.19577201327733623]
    q42: [0.19577201327733623, 0.47382674586238316, 1.8, 1.1382780247770514, 1.8, 0.94662594547111589]
properties:
  dtheta_plus: 0.51165286567070101
  step_length: 0.44999999999999996
  step_height: 0.10000000000000001
  step_duration: 1.3962584336171975
  speed: 0.32228990648544464
  max_abs_torque: 101.85351266540552
  min_normal_force_mg: 0.97847300579659724
  max_friction_ratio: 0.36408566842341616
  swing_clearance_mid: 0.20525674033729949
  cost_of_transport: 0.62083159482528805
  torque_cost: 6394.8005266127539
  zero_dynamics_eigenvalue: 0.50222337532919603
  impact_friction_ratio: 0.1192579329028622
  liftoff_velocity: 0.12764576977220857
provenance:
  command: rcbf gait library --clearance-floor 0.06 --descent-rate 0.1 --speed-min 0.3 --friction 0.5 --torso-max 0.6 --reach-r1 0.5 --touchdown-forward 0 --contact-pull-mass 200 --step-first 0.3 --step-spacing 0.05 --step-count 8 --max-seconds 60 --height-min -0.2 --height-max 0.2 --height-spacing 0.05 --out gaits/heights_grid_pull --loads 0,5,10,15,20 (load 10 kg) (step 0.45 m, height 0.1 m, degree 5, started from rabbit_0.45_+0.05.yaml)
  rcbf_version: 0.1.0
  git: 36f80cc-dirty
  date: 2026-12-22T13:41:12Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 6394.8
  max_constraint_violation: 4.43842e-06
  feasible: true
  evaluations: 2426
  seconds: 0.587561
  nlopt_status: 3
  settings.step_length: 0.45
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
  constraint.periodicity: 1.19249e-06
  constraint.eigenvalue: -0.397777
  constraint.phase_velocity: -0.594673
  constraint.torque_q31: -0.828255
  constraint.torque_q32: -0.80401
  constraint.torque_q41: -0.538928
  constraint.torque_q42: -0.971736
  constraint.normal_force: -0.778473
  constraint.friction+: -0.312682
  constraint.friction-: -0.227903
  constraint.torso: 4.43842e-06
  constraint.contact_pull: -0.614745
  constraint.reach: -1.12287e-08
  constraint.clearance: -8.58167e-08
  constraint.corner_current_back: -3.27069
  constraint.corner_target_near: -2.52278
  constraint.clearance_mid: -3.10513
  constraint.swing_descent: -19.5926
  constraint.touchdown_forward: -4.50028
  constraint.impact_friction+: -0.378063
  constraint.impact_friction-: -0.614901
  constraint.liftoff: -0.187308
  constraint.speed_min: -0.074274
