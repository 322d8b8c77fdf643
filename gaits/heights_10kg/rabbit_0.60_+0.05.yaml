format: rcbf-gait-1
model:
  file: models/rabbit.yaml
  load_mass: 10
  load_position: 0.23999999999999999
  rotor_inertia: false
  femur_length: 0.40000000000000002
  tibia_length: 0.40000000000000002
phase:
  theta_plus: -0.43461510040571971
  theta_minus: 0.35017603569277583
bezier:
  degree: 5
  coefficients:
    q31: [-1.2346144188369772, -1.6907797787011032, -0.82132015867722075, 0.61628908158315765, -0.25044877249104347, -0.20615460758257265]
    q32: [-0.20615460758257265, -0.46537511336046311, -0.43428762910674851, -0.012305427534572221, -1.5, -1.2346144188369772]
    q41: [0.51871228637550204, 1.0450213801539299, 5.082197683525802e-21, 1.5670109524204556e-20, 0, 0.031374936063684196]
    q42: [0.031374936063684196, 0.17216466126530408, 1.8, 0.66438023667871615, 1.1555849306028281, 0.51871228637550204]
properties:
  dtheta_plus: 0.83357276188517282
  step_length: 0.59999999999999987
  step_height: 0.050000000000000003
  step_duration: 1.3552746647640974
  speed: 0.44271468773042949
  max_abs_torque: 68.738097913828
  min_normal_force_mg: 0.70492748232541569
  max_friction_ratio: 0.49999992929466502
  swing_clearance_mid: 0.12146102725452318
  cost_of_transport: 0.31562716534860619
  torque_cost: 2539.0789389683114
  zero_dynamics_eigenvalue: 0.45565753841694784
  impact_friction_ratio: 0.32031226695510429
  liftoff_velocity: 0.25057425950455942
provenance:
  command: rcbf gait library --clearance-floor 0.06 --descent-rate 0.1 --friction 0.5 --step-first 0.3 --step-spacing 0.05 --step-count 8 --max-seconds 60 --height-min -0.2 --height-max 0.2 --height-spacing 0.05 --out /tmp/heights_m10f (step 0.6 m, height 0.05 m, degree 5, started from rabbit_0.60.yaml)
  rcbf_version: 0.1.0
  git: 1920049-dirty
  date: 2026-12-22T08:05:40Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 2539.08
  max_constraint_violation: 1.60568e-06
  feasible: true
  evaluations: 3281
  seconds: 0.874055
  nlopt_status: 3
  settings.step_length: 0.6
  settings.step_height: 0.05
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
  constraint.periodicity: -1.60568e-06
  constraint.eigenvalue: -0.444342
  constraint.phase_velocity: -1.61084
  constraint.torque_q31: -0.790002
  constraint.torque_q32: -0.860205
  constraint.torque_q41: -0.953753
  constraint.torque_q42: -0.99275
  constraint.normal_force: -0.504927
  constraint.friction+: 1.24605e-07
  constraint.friction-: -0.267394
  constraint.clearance: -1.63347e-08
  constraint.corner_current_back: -1.56921
  constraint.corner_target_near: -2.03916e-08
  constraint.clearance_mid: -1.42922
  constraint.swing_descent: -6.44256
  constraint.impact_friction+: -0.781214
  constraint.impact_friction-: -0.171123
  constraint.liftoff: -0.18043
