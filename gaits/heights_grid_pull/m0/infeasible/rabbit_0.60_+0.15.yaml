format: rcbf-gait-1
model:
  file: models/rabbit.yaml
  load_mass: 0
  rotor_inertia: false
  femur_length: 0.40000000000000002
  tibia_length: 0.40000000000000002
phase:
  theta_plus: -0.47012217535336664
  theta_minus: 0.38684666584095367
bezier:
  degree: 5
  coefficients:
    q31: [-1.4015883762880303, -2.3262286848366847, -0.58062441808544907, 0.31637975605108237, 0.50293828931049056, -0.022482967584912972]
    q32: [-0.022482967584912972, -0.82036486435669986, 1.4999999998997904, -1.5, -1.4999980817872223, -1.4015883762880303]
    q41: [1.2, 1.6456985612356072, 0, 1.7994352210183098, 0, 0.15572686498240559]
    q42: [0.15572686498240559, 0.3840685460151308, 1.8, 1.8, 1.8, 1.2]
properties:
  dtheta_plus: 0.67625512992653869
  step_length: 0.60000000000000009
  step_height: 0.14999999999999999
  step_duration: 424200.58076897956
  speed: 1.41442522052265e-06
  max_abs_torque: 126.77364255487123
  min_normal_force_mg: 0.53132486313823279
  max_friction_ratio: 0.8587411053163243
  swing_clearance_mid: 0.16703510521581938
  cost_of_transport: 1.1219421772390643
  torque_cost: 6809309566.7763424
  zero_dynamics_eigenvalue: 0.34596060058748734
  impact_friction_ratio: 0.13253044443099035
  liftoff_velocity: 0.099085507124511724
provenance:
  command: rcbf gait library --clearance-floor 0.06 --descent-rate 0.1 --speed-min 0.3 --friction 0.5 --torso-max 0.6 --reach-r1 0.5 --touchdown-forward 0 --contact-pull-mass 200 --step-first 0.3 --step-spacing 0.05 --step-count 8 --max-seconds 60 --height-min -0.2 --height-max 0.2 --height-spacing 0.05 --out gaits/heights_grid_pull --loads 0,5,10,15,20 (load 0 kg) (step 0.6 m, height 0.15 m, degree 5, started from rabbit_0.60_+0.10.yaml)
  rcbf_version: 0.1.0
  git: 36f80cc-dirty
  date: 2026-12-22T13:43:42Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 15080.7
  max_constraint_violation: 0.279843
  feasible: false
  evaluations: 2863
  seconds: 0.833392
  nlopt_status: "stopped: nlopt roundoff-limited"
  settings.step_length: 0.6
  settings.step_height: 0.15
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
  constraint.periodicity: -0.0989457
  constraint.eigenvalue: -0.554039
  constraint.phase_velocity: 0.279843
  constraint.torque_q31: 0.0389265
  constraint.torque_q32: -0.630701
  constraint.torque_q41: -0.374578
  constraint.torque_q42: -0.962114
  constraint.normal_force: -0.313691
  constraint.friction+: 0.142194
  constraint.friction-: 0.222567
  constraint.torso: 0.0876345
  constraint.contact_pull: 0.180167
  constraint.reach: 0.000149467
  constraint.clearance: 0.003102
  constraint.corner_current_back: -3.06039
  constraint.corner_target_near: -3.39206
  constraint.clearance_mid: -2.3407
  constraint.swing_descent: -16.603
  constraint.touchdown_forward: -3.47256
  constraint.impact_friction+: -0.364284
  constraint.impact_friction-: -0.627048
  constraint.liftoff: -0.109454
  constraint.speed_min: -0.315598
