format: rcbf-gait-1
model:
  file: models/rabbit.yaml
  load_mass: 20
  load_position: 0.23999999999999999
  rotor_inertia: false
  femur_length: 0.40000000000000002
  tibia_length: 0.40000000000000002
phase:
  theta_plus: -0.11778842611889681
  theta_minus: 0.60036912785276686
bezier:
  degree: 5
  coefficients:
    q31: [-0.066620691240758298, 0.15927176041641133, -0.079725118852903787, 0.31940064290879672, 0.23279136214898616, 0.25404685861281123]
    q32: [0.25404685861281123, 0.12630505126509831, -0.84686560261451327, -0.44157335482761634, -0.39771324820206272, -0.066620691240758298]
    q41: [0.11338650972648641, -0.1451453706977352, 0, 0.21790947709626696, 0.64305000709254367, 0.90836651796267465]
    q42: [0.90836651796267465, 1.2763235238940038, 1.8, 1.8, 1.2255701927198972, 0.11338650972648641]
properties:
  dtheta_plus: 0.85751792791841286
  step_length: 0.5
  step_height: -0.20000000000000001
  step_duration: 0.66490126193322863
  speed: 0.75199135364283831
  max_abs_torque: 38.700886675093741
  min_normal_force_mg: 0.19890350968535173
  max_friction_ratio: 0.30752527677971508
  swing_clearance_mid: 0.23535020075878868
  cost_of_transport: 0.31371733518302325
  torque_cost: 270.18267437141321
  zero_dynamics_eigenvalue: 0.23970245753853303
  impact_friction_ratio: 0.17816055305649381
  liftoff_velocity: 0.68366770442099356
provenance:
  command: rcbf gait library --clearance-floor 0.06 --descent-rate 0.1 --speed-min 0.3 --friction 0.5 --torso-max 0.6 --step-first 0.35 --step-spacing 0.05 --step-count 7 --max-seconds 60 --height-min -0.2 --height-max 0.2 --height-spacing 0.05 --out gaits/heights_grid/m20 (step 0.5 m, height -0.2 m, degree 5, started from rabbit_0.50_-0.15.yaml)
  rcbf_version: 0.1.0
  git: 5f7d850-dirty
  date: 2026-12-22T10:33:49Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 270.183
  max_constraint_violation: 2.02727e-06
  feasible: true
  evaluations: 596
  seconds: 0.109278
  nlopt_status: 3
  settings.step_length: 0.5
  settings.step_height: -0.2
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
  constraint.periodicity: 4.39074e-07
  constraint.eigenvalue: -0.660298
  constraint.phase_velocity: -9.31585
  constraint.torque_q31: -0.993161
  constraint.torque_q32: -0.988401
  constraint.torque_q41: -0.988457
  constraint.torque_q42: -0.933433
  constraint.normal_force: 2.02727e-06
  constraint.friction+: -0.0877945
  constraint.friction-: -0.063671
  constraint.torso: -0.820232
  constraint.clearance: 3.80549e-07
  constraint.corner_previous_front: -0.0166696
  constraint.corner_current_front: -4.02131
  constraint.clearance_mid: -3.707
  constraint.swing_descent: -5.94151
  constraint.impact_friction+: -0.667647
  constraint.impact_friction-: -0.31685
  constraint.liftoff: -0.260974
  constraint.speed_min: -1.50664
