format: rcbf-gait-1
model:
  file: models/rabbit.yaml
  load_mass: 20
  load_position: 0.23999999999999999
  rotor_inertia: false
  femur_length: 0.40000000000000002
  tibia_length: 0.40000000000000002
phase:
  theta_plus: -0.29792855686099357
  theta_minus: 0.18375319044109981
bezier:
  degree: 5
  coefficients:
    q31: [-1.1302448054028429, -1.7369699123334448, -0.66052983598118631, -0.1100593862262317, 0.070939883976268853, -0.34205099129223882]
    q32: [-0.34205099129223882, -1.0881591873036025, 1.5, -1.5, -1.4999970000014999, -1.1302448054028429]
    q41: [0.99334644500778946, 1.2616773169416342, 1.0954849160407277e-19, 7.12384586404592e-17, 1.4485586887028621e-20, 0.38032231139076805]
    q42: [0.38032231139076805, 0.94581393264511693, 1.8, 0.28976383675354295, 1.8, 0.99334644500778946]
properties:
  dtheta_plus: 0.32785079931215227
  step_length: 0.34999999999999987
  step_height: 0.10000000000000001
  step_duration: 1.1666661169968835
  speed: 0.30000014134372499
  max_abs_torque: 112.82952164908093
  min_normal_force_mg: 1.146076255269288
  max_friction_ratio: 0.26794736578747247
  swing_clearance_mid: 0.19334926298523572
  cost_of_transport: 1.0363263253541775
  torque_cost: 13888.351577552814
  zero_dynamics_eigenvalue: 0.5125080892057875
  impact_friction_ratio: 0.20153560661328321
  liftoff_velocity: 0.095908755100594753
provenance:
  command: rcbf gait library --clearance-floor 0.06 --descent-rate 0.1 --speed-min 0.3 --friction 0.5 --torso-max 0.6 --step-first 0.35 --step-spacing 0.05 --step-count 7 --max-seconds 60 --height-min -0.2 --height-max 0.2 --height-spacing 0.05 --out gaits/heights_grid/m20 (step 0.35 m, height 0.1 m, degree 5, started from rabbit_0.35_+0.05.yaml)
  rcbf_version: 0.1.0
  git: 5f7d850-dirty
  date: 2026-12-22T10:33:40Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 13888.3
  max_constraint_violation: 1.93162e-06
  feasible: true
  evaluations: 3393
  seconds: 0.576548
  nlopt_status: 3
  settings.step_length: 0.35
  settings.step_height: 0.1
  settings.stone_width: 0.05
  settings.corner_clearance: 0.02
  settings.speed: free
  settings.speed_min: 0.3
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
  constraint.periodicity: 3.25213e-07
  constraint.eigenvalue: -0.387492
  constraint.phase_velocity: -1.68715
  constraint.torque_q31: -0.775718
  constraint.torque_q32: -0.879978
  constraint.torque_q41: -0.4342
  constraint.torque_q42: -0.981988
  constraint.normal_force: -0.946076
  constraint.friction+: -0.40888
  constraint.friction-: -0.457098
  constraint.torso: -0.000676615
  constraint.clearance: 3.5198e-07
  constraint.corner_current_back: -2.1394
  constraint.corner_target_near: -1.4695
  constraint.clearance_mid: -2.86699
  constraint.swing_descent: -24.7471
  constraint.impact_friction+: -0.292582
  constraint.impact_friction-: -0.687708
  constraint.liftoff: -0.192957
  constraint.speed_min: 1.93162e-06
