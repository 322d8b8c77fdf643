format: rcbf-gait-1
model:
  file: models/rabbit.yaml
  load_mass: 5
  load_position: 0.23999999999999999
  rotor_inertia: false
  femur_length: 0.40000000000000002
  tibia_length: 0.40000000000000002
phase:
  theta_plus: -0.50994590109618598
  theta_minus: 0.42386649158055456
bezier:
  degree: 5
  coefficients:
    q31: [-1.5398149864729564, -2.0665127245776884, -0.3778278171696145, -0.077454088499044602, -0.36427402650815022, -0.095849759185825389]
    q32: [-0.095849759185825389, 0.1239761017232463, 1.5, -1.5, -1.5, -1.5398149864729564]
    q41: [1.2, 1.5535296823946281, 0, 0, 1.3055201178964251, 0.17969433077921876]
    q42: [0.17969433077921876, -0.98640935525760742, 1.8, 1.8, 1.8, 1.2]
properties:
  dtheta_plus: 0.96151395955739849
  step_length: 0.65000000000000013
  step_height: 0.14999999999999999
  step_duration: 424885.43445537484
  speed: 1.5298241532642343e-06
  max_abs_torque: 148.60107409385895
  min_normal_force_mg: 0.35360000751491216
  max_friction_ratio: 0.4831217668287347
  swing_clearance_mid: 0.27402578564801566
  cost_of_transport: 0.75104895642746705
  torque_cost: 1300678315.7429743
  zero_dynamics_eigenvalue: 0.46956487927786522
  impact_friction_ratio: 0.21017630065222445
  liftoff_velocity: 0.04737875582642484
provenance:
  command: rcbf gait library --clearance-floor 0.06 --descent-rate 0.1 --speed-min 0.3 --friction 0.5 --torso-max 0.6 --reach-r1 0.5 --step-first 0.3 --step-spacing 0.05 --step-count 8 --max-seconds 60 --height-min -0.2 --height-max 0.2 --height-spacing 0.05 --out gaits/heights_grid --loads 0,5,10,15,20 (load 5 kg) (step 0.65 m, height 0.15 m, degree 5, started from rabbit_0.60_+0.15.yaml)
  rcbf_version: 0.1.0
  git: 1323ce1-dirty
  date: 2026-12-22T11:14:29Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 1.24991e+09
  max_constraint_violation: 20.6782
  feasible: false
  evaluations: 1364
  seconds: 0.237066
  nlopt_status: 3
  settings.step_length: 0.65
  settings.step_height: 0.15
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
  constraint.periodicity: -0.0105081
  constraint.eigenvalue: -0.430435
  constraint.phase_velocity: 20.6782
  constraint.torque_q31: -0.825675
  constraint.torque_q32: -0.681198
  constraint.torque_q41: 0.00644079
  constraint.torque_q42: -0.923685
  constraint.normal_force: -0.147262
  constraint.friction+: -0.271955
  constraint.friction-: 0.00232272
  constraint.torso: 0.00830419
  constraint.reach: -0.4
  constraint.clearance: 0.00021535
  constraint.corner_current_back: -3.87061
  constraint.corner_target_near: -0.0950004
  constraint.clearance_mid: -4.48052
  constraint.swing_descent: -9.07853
  constraint.impact_friction+: -0.694992
  constraint.impact_friction-: -0.283627
  constraint.liftoff: -0.0470361
  constraint.speed_min: 0.999995
