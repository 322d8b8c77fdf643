format: rcbf-gait-1
model:
  file: models/rabbit.yaml
  load_mass: 10
  load_position: 0.23999999999999999
  rotor_inertia: false
  femur_length: 0.40000000000000002
  tibia_length: 0.40000000000000002
phase:
  theta_plus: -0.11347908572902912
  theta_minus: 0.35815338028410482
bezier:
  degree: 5
  coefficients:
    q31: [-0.088565909590128125, 0.094561730065137975, 0.0057236710115782016, 0.22422815396857765, 0.10557416876561933, 0.053612309042102221]
    q32: [0.053612309042102221, -0.093809533687198174, -0.65277729296908737, -0.62115626693841897, -0.326021188693639, -0.088565909590128125]
    q41: [0.1175248661763519, -0.074114157529720073, 4.290125263147485e-17, 0, 0.45625417440601657, 0.77643336093815907]
    q42: [0.77643336093815907, 1.2009954199186033, 1.7999999999999996, 1.8, 0.85648592452638583, 0.1175248661763519]
properties:
  dtheta_plus: 0.7433246771950488
  step_length: 0.34999999999999998
  step_height: -0.10000000000000001
  step_duration: 0.60705355880843204
  speed: 0.57655538777666493
  max_abs_torque: 20.028897195609137
  min_normal_force_mg: 0.2000006806203759
  max_friction_ratio: 0.26350002566236819
  swing_clearance_mid: 0.21923049724843469
  cost_of_transport: 0.19690531595520352
  torque_cost: 109.44795154557892
  zero_dynamics_eigenvalue: 0.35406711764069404
  impact_friction_ratio: 0.18505683001220125
  liftoff_velocity: 0.72393689173104858
provenance:
  command: rcbf gait library --clearance-floor 0.06 --descent-rate 0.1 --speed-min 0.3 --friction 0.5 --torso-max 0.6 --reach-r1 0.5 --step-first 0.3 --step-spacing 0.05 --step-count 8 --max-seconds 60 --height-min -0.2 --height-max 0.2 --height-spacing 0.05 --out gaits/heights_grid --loads 0,5,10,15,20 (load 10 kg) (step 0.35 m, height -0.1 m, degree 5, started from rabbit_0.35_-0.05.yaml)
  rcbf_version: 0.1.0
  git: 1323ce1-dirty
  date: 2026-12-22T11:13:56Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 109.447
  max_constraint_violation: 9.0197e-06
  feasible: true
  evaluations: 850
  seconds: 0.137675
  nlopt_status: 3
  settings.step_length: 0.35
  settings.step_height: -0.1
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
  constraint.periodicity: -9.0197e-06
  constraint.eigenvalue: -0.545933
  constraint.phase_velocity: -6.20261
  constraint.torque_q31: -0.999168
  constraint.torque_q32: -0.995195
  constraint.torque_q41: -0.982171
  constraint.torque_q42: -0.995455
  constraint.normal_force: 3.47467e-06
  constraint.friction+: -0.0609851
  constraint.friction-: -0.139011
  constraint.torso: -0.860541
  constraint.reach: -0.4
  constraint.clearance: -4.15839e-07
  constraint.corner_previous_front: -0.249964
  constraint.corner_current_front: -3.02715
  constraint.clearance_mid: -3.38461
  constraint.swing_descent: -6.83959
  constraint.impact_friction+: -0.67362
  constraint.impact_friction-: -0.309685
  constraint.liftoff: -0.441274
  constraint.speed_min: -0.921866
