format: rcbf-gait-1
model:
  file: models/rabbit.yaml
  load_mass: 20
  load_position: 0.23999999999999999
  rotor_inertia: false
  femur_length: 0.40000000000000002
  tibia_length: 0.40000000000000002
phase:
  theta_plus: -0.54813122128988545
  theta_minus: 0.36469902278178429
bezier:
  degree: 5
  coefficients:
    q31: [-1.3466782409984273, -2.3548081345443652, -0.40542092819248293, 0.19621139481570657, 0.3424281444890025, 0.059167032151394128]
    q32: [0.059167032151394128, -0.59104806721038305, 1.2255741054995695, -1.2068749652676627, -1.5, -1.3466782409984273]
    q41: [1.0114798398228784, 1.7134026210807329, 0, 0, 6.629976103712798e-11, 0.025449781666575001]
    q42: [0.025449781666575001, 0.11801905018297015, 1.8, 1.8, 1.6106476471009483, 1.0114798398228784]
properties:
  dtheta_plus: 0.38057383965638336
  step_length: 0.65000000000000013
  step_height: 0.14999999999999999
  step_duration: 795684.14946262585
  speed: 8.1690706097260437e-07
  max_abs_torque: 81.996748685689695
  min_normal_force_mg: 1.1284951015547602
  max_friction_ratio: 0.39312754830781854
  swing_clearance_mid: 0.26619884864578391
  cost_of_transport: 0.60928063901857243
  torque_cost: 2943613817.2093773
  zero_dynamics_eigenvalue: 0.37765211460801024
  impact_friction_ratio: 0.073770612842651573
  liftoff_velocity: 0.037948788249772547
provenance:
  command: rcbf gait library --clearance-floor 0.06 --descent-rate 0.1 --speed-min 0.3 --friction 0.5 --torso-max 0.6 --reach-r1 0.5 --touchdown-forward 0 --contact-pull-mass 200 --step-first 0.3 --step-spacing 0.05 --step-count 8 --max-seconds 60 --height-min -0.2 --height-max 0.2 --height-spacing 0.05 --out gaits/heights_grid_pull --loads 0,5,10,15,20 (load 20 kg) (step 0.65 m, height 0.15 m, degree 5, started from rabbit_0.65_+0.10.yaml)
  rcbf_version: 0.1.0
  git: 36f80cc-dirty
  date: 2026-12-22T13:44:21Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 1.00247e+08
  max_constraint_violation: 2.82489
  feasible: false
  evaluations: 1444
  seconds: 0.249281
  nlopt_status: 3
  settings.step_length: 0.65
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
  constraint.periodicity: -0.466408
  constraint.eigenvalue: -0.522348
  constraint.phase_velocity: 2.82489
  constraint.torque_q31: -0.222115
  constraint.torque_q32: -0.858273
  constraint.torque_q41: -0.13795
  constraint.torque_q42: -0.979364
  constraint.normal_force: -0.758314
  constraint.friction+: -0.348664
  constraint.friction-: -0.0437688
  constraint.torso: 0.00199703
  constraint.contact_pull: 0.243436
  constraint.reach: -0.4
  constraint.clearance: 0.108279
  constraint.corner_current_back: -4.19695
  constraint.corner_target_near: -0.914183
  constraint.clearance_mid: -4.32398
  constraint.swing_descent: -13.4172
  constraint.touchdown_forward: 0.745473
  constraint.impact_friction+: -0.572216
  constraint.impact_friction-: -0.425074
  constraint.liftoff: -0.0622122
  constraint.speed_min: 0.999984
