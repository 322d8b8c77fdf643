format: rcbf-gait-1
model:
  file: models/rabbit.yaml
  load_mass: 5
  load_position: 0.23999999999999999
  rotor_inertia: false
  femur_length: 0.40000000000000002
  tibia_length: 0.40000000000000002
phase:
  theta_plus: -0.44186166887396516
  theta_minus: 0.38061280874886971
bezier:
  degree: 5
  coefficients:
    q31: [-1.3114671490402208, -1.6830086376973983, -0.99492753733491357, 0.51168223170233529, -0.4627338074614013, -0.070684213844039834]
    q32: [-0.070684213844039834, 0.28039743958785684, 0.29788778038189295, -1.4599123359365132, -1.5, -1.3114671490402208]
    q41: [0.96074642420520584, 1.2756389478144627, 9.7710756179940697e-17, 0, 1.1251200497679374, 0.12412950905851389]
    q42: [0.12412950905851389, -1.0258554046023936, 1.8, 1.8, 1.8, 0.96074642420520584]
properties:
  dtheta_plus: 1.0043793924392252
  step_length: 0.60000000000000009
  step_height: 0.10000000000000001
  step_duration: 1.2280812938504344
  speed: 0.48856700529881447
  max_abs_torque: 122.05538710137046
  min_normal_force_mg: 0.19999884286757347
  max_friction_ratio: 0.44286582599578067
  swing_clearance_mid: 0.17742944494920065
  cost_of_transport: 0.52475517833866836
  torque_cost: 4840.8861567147087
  zero_dynamics_eigenvalue: 0.51897018249914151
  impact_friction_ratio: 0.27023039267126558
  liftoff_velocity: 0.10184772891415597
provenance:
  command: rcbf gait library --clearance-floor 0.06 --descent-rate 0.1 --speed-min 0.3 --friction 0.5 --torso-max 0.6 --reach-r1 0.5 --step-first 0.3 --step-spacing 0.05 --step-count 8 --max-seconds 60 --height-min -0.2 --height-max 0.2 --height-spacing 0.05 --out gaits/heights_grid --loads 0,5,10,15,20 (load 5 kg) (step 0.6 m, height 0.1 m, degree 5, started from rabbit_0.65_+0.10.yaml)
  rcbf_version: 0.1.0
  git: 1323ce1-dirty
  date: 2026-12-22T11:14:30Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 4840.89
  max_constraint_violation: 4.11536e-06
  feasible: true
  evaluations: 443
  seconds: 0.0731436
  nlopt_status: 3
  settings.step_length: 0.6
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
  constraint.periodicity: 5.25473e-07
  constraint.eigenvalue: -0.38103
  constraint.phase_velocity: -2.76482
  constraint.torque_q31: -0.801004
  constraint.torque_q32: -0.805443
  constraint.torque_q41: -0.337889
  constraint.torque_q42: -0.920026
  constraint.normal_force: 6.91572e-07
  constraint.friction+: -0.175254
  constraint.friction-: -0.0247453
  constraint.torso: 4.11536e-06
  constraint.reach: -0.4
  constraint.clearance: -2.39594e-08
  constraint.corner_current_back: -3.41622
  constraint.corner_target_near: -0.147268
  constraint.clearance_mid: -2.54859
  constraint.swing_descent: -9.86127
  constraint.impact_friction+: -0.74356
  constraint.impact_friction-: -0.221813
  constraint.liftoff: -0.0862106
  constraint.speed_min: -0.628547
