format: rcbf-gait-1
model:
  file: models/rabbit.yaml
  load_mass: 10
  load_position: 0.23999999999999999
  rotor_inertia: false
  femur_length: 0.40000000000000002
  tibia_length: 0.40000000000000002
phase:
  theta_plus: -0.58921935257885338
  theta_minus: 0.13163739141487196
bezier:
  degree: 5
  coefficients:
    q31: [-1.3701780534249131, -2.2681969601051413, -0.88107252490980326, 0.65505105485190807, 0.24995719869229621, -0.24095922328419156]
    q32: [-0.24095922328419156, -1.0958035615914747, 0.83196579471888421, -1.5, -1.5, -1.3701780534249131]
    q41: [0.95119370778171675, 1.2563999763300209, 0, 0, 1.1621556734125018e-19, 0.13446953548772453]
    q42: [0.13446953548772453, 0.35472584299118892, 1.8, 1.321399878481448, 1.8, 0.95119370778171675]
properties:
  dtheta_plus: 0
  step_length: 0.49999999999999994
  step_height: 0.20000000000000001
  step_duration: 720856.74399372633
  speed: 6.936190916795411e-07
  max_abs_torque: 173.23009589997673
  min_normal_force_mg: 0.38932844746735196
  max_friction_ratio: 1.8158634693914713
  swing_clearance_mid: 0.15161308576994698
  cost_of_transport: 1.6515888126782619
  torque_cost: 12825238041.230474
  zero_dynamics_eigenvalue: 0.43978751265084426
  impact_friction_ratio: 0.15450868310578947
  liftoff_velocity: 0
provenance:
  command: rcbf gait library --clearance-floor 0.06 --descent-rate 0.1 --speed-min 0.3 --friction 0.5 --torso-max 0.6 --reach-r1 0.5 --touchdown-forward 0 --contact-pull-mass 200 --step-first 0.3 --step-spacing 0.05 --step-count 8 --max-seconds 60 --height-min -0.2 --height-max 0.2 --height-spacing 0.05 --out gaits/heights_grid_pull --loads 0,5,10,15,20 (load 10 kg) (step 0.5 m, height 0.2 m, degree 5, started from rabbit_0.50_+0.10.yaml)
  rcbf_version: 0.1.0
  git: 36f80cc-dirty
  date: 2026-12-22T13:41:16Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 1.1702e+10
  max_constraint_violation: 294.236
  feasible: false
  evaluations: 1236
  seconds: 0.38212
  nlopt_status: 3
  settings.step_length: 0.5
  settings.step_height: 0.2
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
  constraint.periodicity: -0.962499
  constraint.eigenvalue: -0.460212
  constraint.phase_velocity: 294.236
  constraint.torque_q31: 0.266113
  constraint.torque_q32: -0.416104
  constraint.torque_q41: -0.626858
  constraint.torque_q42: -0.965214
  constraint.normal_force: -0.193373
  constraint.friction+: -0.418842
  constraint.friction-: 0.553445
  constraint.torso: 0.112556
  constraint.contact_pull: -0.393373
  constraint.reach: -0.4
  constraint.clearance: 0.223356
  constraint.corner_current_back: -3.44374
  constraint.corner_target_near: -2.07546
  constraint.clearance_mid: -2.03226
  constraint.swing_descent: -16.7522
  constraint.touchdown_forward: 2.66446
  constraint.impact_friction+: -0.646833
  constraint.impact_friction-: -0.34144
  constraint.liftoff: -0.157843
  constraint.speed_min: 0.999997
