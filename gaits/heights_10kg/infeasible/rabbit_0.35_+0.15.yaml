format: rcbf-gait-1
model:
  file: models/rabbit.yaml
  load_mass: 10
  load_position: 0.23999999999999999
  rotor_inertia: false
  femur_length: 0.40000000000000002
  tibia_length: 0.40000000000000002
phase:
  theta_plus: -0.37769418732977678
  theta_minus: 0.13856302723999969
bezier:
  degree: 5
  coefficients:
    q31: [-1.5776941873167889, -3.4270322694344575, -1.0041761673066443, -0.95917187136466198, 0.39284155580889552, -0.73094360454608687]
    q32: [-0.73094360454608687, -2.7536420148092331, 1.5, -1.4999999999931395, -1.4999999999881308, -1.5776941873167889]
    q41: [1.2, 1.6499489183697527, 3.1187270647936582e-11, 0, 0, 0.53901326359814861]
    q42: [0.53901326359814861, 1.4045302441108232, 1.7999999999859095, 1.8, 1.8, 1.2]
properties:
  dtheta_plus: 0.15441272262221611
  step_length: 0.34999999999999992
  step_height: 0.14999999999999999
  step_duration: 413867.12206951377
  speed: 8.4568205913494467e-07
  max_abs_torque: 236.89131115295382
  min_normal_force_mg: 0.78280071293084197
  max_friction_ratio: 0.62555320498878464
  swing_clearance_mid: 0.49049564617040242
  cost_of_transport: 2.8666531848099956
  torque_cost: 16555795991.01965
  zero_dynamics_eigenvalue: 0.41019009111668525
  impact_friction_ratio: 0.35182064818280262
  liftoff_velocity: 0.054793859433816164
provenance:
  command: rcbf gait library --clearance-floor 0.06 --descent-rate 0.1 --friction 0.5 --step-first 0.3 --step-spacing 0.05 --step-count 8 --max-seconds 60 --height-min -0.2 --height-max 0.2 --height-spacing 0.05 --out /tmp/heights_m10f (step 0.35 m, height 0.15 m, degree 5, started from rabbit_0.35_+0.10.yaml)
  rcbf_version: 0.1.0
  git: 1920049-dirty
  date: 2026-12-22T08:05:25Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 7.155e+09
  max_constraint_violation: 54.3425
  feasible: false
  evaluations: 1111
  seconds: 0.237363
  nlopt_status: 3
  settings.step_length: 0.35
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
  constraint.periodicity: -0.238238
  constraint.eigenvalue: -0.48981
  constraint.phase_velocity: 54.3425
  constraint.torque_q31: 1.31608
  constraint.torque_q32: -0.486823
  constraint.torque_q41: -0.647992
  constraint.torque_q42: -0.987749
  constraint.normal_force: -0.601491
  constraint.friction+: -0.146903
  constraint.friction-: 0.0136673
  constraint.clearance: 0.00577249
  constraint.corner_current_back: -4.86087
  constraint.corner_target_near: -1.88295
  constraint.clearance_mid: -8.80991
  constraint.swing_descent: -31.4452
  constraint.impact_friction+: -0.139781
  constraint.impact_friction-: -0.803541
  constraint.liftoff: -0.207272
