format: rcbf-gait-1
model:
  file: models/rabbit.yaml
  load_mass: 15
  load_position: 0.23999999999999999
  rotor_inertia: false
  femur_length: 0.40000000000000002
  tibia_length: 0.40000000000000002
phase:
  theta_plus: -0.37889841076918351
  theta_minus: 0.29951024327770087
bezier:
  degree: 5
  coefficients:
    q31: [-1.161274155118851, -1.7496869762859042, -0.84954971138067004, 0.54950041691839013, 0.22100904153816314, -0.061061336813520883]
    q32: [-0.061061336813520883, -0.59817486629811201, 1.0959619249140646, -1.4788062621584948, -1.5, -1.161274155118851]
    q41: [0.93445261479773223, 1.1978740617248496, 0, 0, 0, 0.090844286280840666]
    q42: [0.090844286280840666, 0.24834022934594968, 1.8, 1.2964079513708355, 1.8, 0.93445261479773223]
properties:
  dtheta_plus: 0.57252536289014888
  step_length: 0.50000000000000011
  step_height: 0.10000000000000001
  step_duration: 1.4582886488104498
  speed: 0.34286764860157032
  max_abs_torque: 111.75866849119578
  min_normal_force_mg: 1.1191098642518025
  max_friction_ratio: 0.38498872197838524
  swing_clearance_mid: 0.21135360449566809
  cost_of_transport: 0.602899726756711
  torque_cost: 7070.5400480447497
  zero_dynamics_eigenvalue: 0.49973856131966793
  impact_friction_ratio: 0.059090509530171052
  liftoff_velocity: 0.11008456750809137
provenance:
  command: rcbf gait library --clearance-floor 0.06 --descent-rate 0.1 --speed-min 0.3 --friction 0.5 --torso-max 0.6 --reach-r1 0.5 --step-first 0.3 --step-spacing 0.05 --step-count 8 --max-seconds 60 --height-min -0.2 --height-max 0.2 --height-spacing 0.05 --out gaits/heights_grid --loads 0,5,10,15,20 (load 15 kg) (step 0.5 m, height 0.1 m, degree 5, started from rabbit_0.50_+0.05.yaml)
  rcbf_version: 0.1.0
  git: 1323ce1-dirty
  date: 2026-12-22T11:14:43Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 7070.54
  max_constraint_violation: 3.39783e-06
  feasible: true
  evaluations: 4773
  seconds: 0.776447
  nlopt_status: 3
  settings.step_length: 0.5
  settings.step_height: 0.1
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
  constraint.periodicity: -3.39783e-06
  constraint.eigenvalue: -0.400261
  constraint.phase_velocity: -0.923338
  constraint.torque_q31: -0.792046
  constraint.torque_q32: -0.778112
  constraint.torque_q41: -0.444885
  constraint.torque_q42: -0.968873
  constraint.normal_force: -0.919109
  constraint.friction+: -0.276764
  constraint.friction-: -0.216715
  constraint.torso: 4.41201e-09
  constraint.reach: -0.181263
  constraint.clearance: -1.38852e-10
  constraint.corner_current_back: -3.43769
  constraint.corner_target_near: -2.64805
  constraint.clearance_mid: -3.22707
  constraint.swing_descent: -17.5709
  constraint.impact_friction+: -0.440142
  constraint.impact_friction-: -0.558117
  constraint.liftoff: -0.143046
  constraint.speed_min: -0.142977
