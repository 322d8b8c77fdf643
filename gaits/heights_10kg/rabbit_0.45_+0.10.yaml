format: rcbf-gait-1
model:
  file: models/rabbit.yaml
  load_mass: 10
  load_position: 0.23999999999999999
  rotor_inertia: false
  femur_length: 0.40000000000000002
  tibia_length: 0.40000000000000002
phase:
  theta_plus: -0.35917553184186107
  theta_minus: 0.24936068267938138
bezier:
  degree: 5
  coefficients:
    q31: [-1.1244904685236765, -2.0444987956311551, -0.80388457264468416, 0.35724791906811576, 0.47593576594922543, -0.12666126823049367]
    q32: [-0.12666126823049367, -1.1333961132185584, 0.61305754395677658, -1.5, -1.5, -1.1244904685236765]
    q41: [0.90402857759961186, 0.97661114643231939, 4.0895809484621688e-21, 0.034642227709057644, 7.024417761800311e-21, 0.12544260605573107]
    q42: [0.12544260605573107, 0.330610298892202, 1.8, 0.53947679643242952, 1.8, 0.90402857759961186]
properties:
  dtheta_plus: 0.37991683206499116
  step_length: 0.45000000000000007
  step_height: 0.10000000000000001
  step_duration: 1.470511931003927
  speed: 0.30601587822057486
  max_abs_torque: 64.240202304213028
  min_normal_force_mg: 1.0314256417384662
  max_friction_ratio: 0.27986400329642952
  swing_clearance_mid: 0.11500781059219051
  cost_of_transport: 0.6791514072827316
  torque_cost: 6243.9031214237293
  zero_dynamics_eigenvalue: 0.54236103339358432
  impact_friction_ratio: 0.23500639735531892
  liftoff_velocity: 0.1368963279654288
provenance:
  command: rcbf gait library --clearance-floor 0.06 --descent-rate 0.1 --friction 0.5 --step-first 0.3 --step-spacing 0.05 --step-count 8 --max-seconds 60 --height-min -0.2 --height-max 0.2 --height-spacing 0.05 --out /tmp/heights_m10f (step 0.45 m, height 0.1 m, degree 5, started from rabbit_0.45_+0.05.yaml)
  rcbf_version: 0.1.0
  git: 1920049-dirty
  date: 2026-12-22T08:05:31Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 6243.9
  max_constraint_violation: 2.36475e-06
  feasible: true
  evaluations: 4997
  seconds: 1.22657
  nlopt_status: 3
  settings.step_length: 0.45
  settings.step_height: 0.1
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
  constraint.periodicity: -2.36475e-06
  constraint.eigenvalue: -0.357639
  constraint.phase_velocity: -2.10629
  constraint.torque_q31: -0.830491
  constraint.torque_q32: -0.952589
  constraint.torque_q41: -0.816586
  constraint.torque_q42: -0.992744
  constraint.normal_force: -0.831425
  constraint.friction+: -0.40774
  constraint.friction-: -0.305157
  constraint.clearance: -3.45363e-12
  constraint.corner_current_back: -1.98147
  constraint.corner_target_near: -2.71464
  constraint.clearance_mid: -1.30016
  constraint.swing_descent: -25.506
  constraint.impact_friction+: -0.257966
  constraint.impact_friction-: -0.715514
  constraint.liftoff: -0.266697
