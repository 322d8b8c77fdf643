format: rcbf-gait-1
model:
  file: models/rabbit.yaml
  load_mass: 10
  load_position: 0.23999999999999999
  rotor_inertia: false
  femur_length: 0.40000000000000002
  tibia_length: 0.40000000000000002
phase:
  theta_plus: -0.37602852137684328
  theta_minus: 0.075145909542290584
bezier:
  degree: 5
  coefficients:
    q31: [-1.168785536400117, -2.2558252660628595, -1.0219764955910819, -0.83775548691579527, 0.25991477740967084, -0.40890531081882975]
    q32: [-0.40890531081882975, -1.6900853884876459, 1.4999999999868325, -0.19181164114869248, -1.4999999999871143, -1.168785536400117]
    q41: [1.2, 1.7323441036503251, 1.7229349306537642e-11, 1.8, 3.7307412481239923e-16, 0.58258841067569311]
    q42: [0.58258841067569311, 1.5904643716539584, 1.7999999999905854, 0.044939835354874627, 1.8, 1.2]
properties:
  dtheta_plus: 0.29317986689060921
  step_length: 0.29999999999999993
  step_height: 0.14999999999999999
  step_duration: 103018.80736463417
  speed: 2.9120896239669379e-06
  max_abs_torque: 993387153.07929409
  min_normal_force_mg: -2050998.5770392327
  max_friction_ratio: 72.637973593086883
  swing_clearance_mid: 0.24320599384383212
  cost_of_transport: 127509.00207740827
  torque_cost: 39297420335373.508
  zero_dynamics_eigenvalue: 45183.848587110391
  impact_friction_ratio: 0.32315057825670573
  liftoff_velocity: 0.10787628923250353
provenance:
  command: rcbf gait library --clearance-floor 0.06 --descent-rate 0.1 --friction 0.5 --torso-max 0.6 --step-first 0.3 --step-spacing 0.05 --step-count 8 --max-seconds 60 --height-min -0.2 --height-max 0.2 --height-spacing 0.05 --out /tmp/heights_t6 (step 0.3 m, height 0.15 m, degree 5, started from rabbit_0.30_+0.10.yaml)
  rcbf_version: 0.1.0
  git: e2a947f-dirty
  date: 2026-12-22T08:27:36Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 1.19936e+16
  max_constraint_violation: 1.85979e+11
  feasible: false
  evaluations: 1152
  seconds: 0.300906
  nlopt_status: 3
  settings.step_length: 0.3
  settings.step_height: 0.15
  settings.stone_width: 0.05
  settings.corner_clearance: 0.02
  settings.speed: free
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
  constraint.periodicity: -7961.85
  constraint.eigenvalue: 45182.9
  constraint.phase_velocity: 3.61642e+07
  constraint.torque_q31: 1.85979e+11
  constraint.torque_q32: 1.05947e+11
  constraint.torque_q41: 3.11244e+10
  constraint.torque_q42: 7.72551e+09
  constraint.normal_force: 185611
  constraint.friction+: 195557
  constraint.friction-: 161150
  constraint.torso: 0.138444
  constraint.clearance: 0.693774
  constraint.corner_current_back: -1.18435
  constraint.corner_target_near: -0.416221
  constraint.clearance_mid: -3.86412
  constraint.swing_descent: -34.3478
  constraint.impact_friction+: -0.168281
  constraint.impact_friction-: -0.783269
  constraint.liftoff: -0.200344
