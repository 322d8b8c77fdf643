format: rcbf-gait-1
model:
  file: models/rabbit.yaml
  load_mass: 15
  load_position: 0.23999999999999999
  rotor_inertia: false
  femur_length: 0.40000000000000002
  tibia_length: 0.40000000000000002
phase:
  theta_plus: -0.20845675406630243
  theta_minus: 0.35682452812749932
bezier:
  degree: 5
  coefficients:
    q31: [-0.23035045816418093, -0.15689657482212185, -0.053909914370269429, 0.29375953121398823, -0.16066919814002076, -0.15851396669864465]
    q32: [-0.15851396669864465, -0.29713038400439024, -0.66257931834582873, -0.71612787443600712, -0.57552523287250412, -0.23035045816418093]
    q41: [0.15721754025939338, -0.14896356196656146, 2.0434669852509996e-20, 0.41526679024648794, 0.95934426232582493, 1.144107121715924]
    q42: [1.144107121715924, 1.2460893996255127, 1.4619201427761459, 1.3133710331837265, 0.72826899310929671, 0.15721754025939338]
properties:
  dtheta_plus: 0.53311159283165088
  step_length: 0.40000000000000002
  step_height: -0.14999999999999999
  step_duration: 1.3333333475399003
  speed: 0.29999999680352246
  max_abs_torque: 84.42220217585016
  min_normal_force_mg: 1.0565226284638549
  max_friction_ratio: 0.42357249101830818
  swing_clearance_mid: 0.13361139620342133
  cost_of_transport: 0.58911272540673609
  torque_cost: 4638.2901120540928
  zero_dynamics_eigenvalue: 0.43660893682620633
  impact_friction_ratio: 0.13449268278648424
  liftoff_velocity: 0.34633818420357182
provenance:
  command: rcbf gait library --clearance-floor 0.06 --descent-rate 0.1 --speed-min 0.3 --friction 0.5 --torso-max 0.6 --reach-r1 0.5 --touchdown-forward 0 --contact-pull-mass 200 --step-first 0.3 --step-spacing 0.05 --step-count 8 --max-seconds 60 --height-min -0.2 --height-max 0.2 --height-spacing 0.05 --out gaits/heights_grid_pull --loads 0,5,10,15,20 (load 15 kg) (step 0.4 m, height -0.15 m, degree 5, started from rabbit_0.40_-0.10.yaml)
  rcbf_version: 0.1.0
  git: 36f80cc-dirty
  date: 2026-12-22T13:42:46Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 4638.28
  max_constraint_violation: 5.27253e-06
  feasible: true
  evaluations: 4760
  seconds: 0.85477
  nlopt_status: 3
  settings.step_length: 0.4
  settings.step_height: -0.15
  settings.stone_width: 0.05
  settings.corner_clearance: 0.02
  settings.speed: free
  settings.reach_R1: 0.5
  settings.speed_min: 0.3
  settings.contact_pull_mass: 200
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
  constraint.periodicity: -4.23497e-06
  constraint.eigenvalue: -0.463391
  constraint.phase_velocity: -0.0894472
  constraint.torque_q31: -0.912958
  constraint.torque_q32: -0.976419
  constraint.torque_q41: -0.68724
  constraint.torque_q42: -0.9963
  constraint.normal_force: -0.856586
  constraint.friction+: -0.0876426
  constraint.friction-: -0.538888
  constraint.torso: -0.770277
  constraint.contact_pull: 5.27253e-06
  constraint.reach: -0.391321
  constraint.clearance: 9.00446e-12
  constraint.corner_previous_front: -4.12908e-10
  constraint.corner_current_front: -2.55426
  constraint.clearance_mid: -1.67223
  constraint.swing_descent: -7.35889
  constraint.touchdown_forward: -2.95482e-11
  constraint.impact_friction+: -0.628831
  constraint.impact_friction-: -0.362246
  constraint.liftoff: -0.231453
  constraint.speed_min: -3.06425e-05
