format: rcbf-gait-1
model:
  file: models/rabbit.yaml
  load_mass: 5
  load_position: 0.23999999999999999
  rotor_inertia: false
  femur_length: 0.40000000000000002
  tibia_length: 0.40000000000000002
phase:
  theta_plus: -0.15238760814652333
  theta_minus: 0.73176095482566317
bezier:
  degree: 5
  coefficients:
    q31: [-0.10675252082876725, 0.12311948836679716, 0.24575325739695397, 0.42308270677549226, 0.56307179736747892, 0.70011103756369886]
    q32: [0.70011103756369886, 0.61581855182329792, 0.024147844503696298, -0.5138158425816638, -0.44574159501253452, -0.10675252082876725]
    q41: [0.13765760836491697, -0.0025225583661006579, 0, 0, 0.15678052068929946, 0.29222761752435777]
    q42: [0.29222761752435777, 0.65343491182612357, 1.8, 1.8, 1.3213869639657048, 0.13765760836491697]
properties:
  dtheta_plus: 1.3813306870059594
  step_length: 0.64999999999999991
  step_height: -0.20000000000000001
  step_duration: 0.57730984699495458
  speed: 1.1259118537184429
  max_abs_torque: 38.915681084690149
  min_normal_force_mg: 0.19761720497872814
  max_friction_ratio: 0.44512495743276981
  swing_clearance_mid: 0.25590954863053783
  cost_of_transport: 0.18430099282253734
  torque_cost: 123.99655675167803
  zero_dynamics_eigenvalue: 0.30450200881850309
  impact_friction_ratio: 0.28354401187793826
  liftoff_velocity: 0.78768874534503264
provenance:
  command: rcbf gait library --clearance-floor 0.06 --descent-rate 0.1 --speed-min 0.3 --friction 0.5 --torso-max 0.6 --reach-r1 0.5 --step-first 0.3 --step-spacing 0.05 --step-count 8 --max-seconds 60 --height-min -0.2 --height-max 0.2 --height-spacing 0.05 --out gaits/heights_grid --loads 0,5,10,15,20 (load 5 kg) (step 0.65 m, height -0.2 m, degree 5, started from rabbit_0.65_-0.15.yaml)
  rcbf_version: 0.1.0
  git: 1323ce1-dirty
  date: 2026-12-22T11:14:30Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 123.997
  max_constraint_violation: 7.0619e-07
  feasible: true
  evaluations: 560
  seconds: 0.0910373
  nlopt_status: 3
  settings.step_length: 0.65
  settings.step_height: -0.2
  settings.stone_width: 0.05
  settings.corner_clearance: 0.02
  settings.speed: free
  settings.reach_R1: 0.5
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
  constraint.periodicity: 7.0619e-07
  constraint.eigenvalue: -0.595498
  constraint.phase_velocity: -30.8343
  constraint.torque_q31: -0.996619
  constraint.torque_q32: -0.996651
  constraint.torque_q41: -0.998042
  constraint.torque_q42: -0.932692
  constraint.normal_force: 4.18974e-07
  constraint.friction+: -0.0121226
  constraint.friction-: -0.150617
  constraint.torso: -0.809227
  constraint.reach: -0.4
  constraint.clearance: 5.11633e-07
  constraint.corner_previous_front: -0.081227
  constraint.corner_current_front: -3.76059
  constraint.clearance_mid: -4.11819
  constraint.swing_descent: -4.51669
  constraint.impact_friction+: -0.753827
  constraint.impact_friction-: -0.208247
  constraint.liftoff: -0.269149
  constraint.speed_min: -2.75304
