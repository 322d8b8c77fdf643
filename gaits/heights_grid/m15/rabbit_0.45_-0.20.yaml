format: rcbf-gait-1
model:
  file: models/rabbit.yaml
  load_mass: 15
  load_position: 0.23999999999999999
  rotor_inertia: false
  femur_length: 0.40000000000000002
  tibia_length: 0.40000000000000002
phase:
  theta_plus: -0.10536751984732103
  theta_minus: 0.55214177100941464
bezier:
  degree: 5
  coefficients:
    q31: [-0.045623730586720604, 0.16819482953507919, -0.041206642510328378, 0.33074727341948396, 0.18075612978176689, 0.16106606951989527]
    q32: [0.16106606951989527, 0.018246116035959631, -0.80295684681857493, -0.36096225577791424, -0.33287172865069792, -0.045623730586720604]
    q41: [0.12029173728624873, -0.16636365196256789, 0, 0.26512629682377198, 0.73411593373870199, 1.0219307187864883]
    q42: [1.0219307187864883, 1.3900732982864514, 1.8, 1.8, 1.1603372150564342, 0.12029173728624873]
properties:
  dtheta_plus: 0.73509168512931156
  step_length: 0.44999999999999996
  step_height: -0.20000000000000001
  step_duration: 0.68330569992684009
  speed: 0.65856321709035992
  max_abs_torque: 34.848358913533517
  min_normal_force_mg: 0.1990824825010287
  max_friction_ratio: 0.27456758729753744
  swing_clearance_mid: 0.2398290413500464
  cost_of_transport: 0.33423513311882092
  torque_cost: 290.80166566460082
  zero_dynamics_eigenvalue: 0.22829007369427248
  impact_friction_ratio: 0.16803585693494516
  liftoff_velocity: 0.65200705127112746
provenance:
  command: rcbf gait library --clearance-floor 0.06 --descent-rate 0.1 --speed-min 0.3 --friction 0.5 --torso-max 0.6 --step-first 0.35 --step-spacing 0.05 --step-count 7 --max-seconds 60 --height-min -0.2 --height-max 0.2 --height-spacing 0.05 --out gaits/heights_grid/m15 (step 0.45 m, height -0.2 m, degree 5, started from rabbit_0.45_-0.15.yaml)
  rcbf_version: 0.1.0
  git: 5f7d850-dirty
  date: 2026-12-22T10:33:27Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 290.801
  max_constraint_violation: 5.24418e-06
  feasible: true
  evaluations: 664
  seconds: 0.107807
  nlopt_status: 3
  settings.step_length: 0.45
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
  constraint.periodicity: -1.68673e-06
  constraint.eigenvalue: -0.67171
  constraint.phase_velocity: -6.86987
  constraint.torque_q31: -0.992926
  constraint.torque_q32: -0.991349
  constraint.torque_q41: -0.988437
  constraint.torque_q42: -0.946026
  constraint.normal_force: 5.24418e-06
  constraint.friction+: -0.0977523
  constraint.friction-: -0.0616279
  constraint.torso: -0.794139
  constraint.clearance: -1.21418e-06
  constraint.corner_previous_front: -0.0581507
  constraint.corner_current_front: -3.89111
  constraint.clearance_mid: -3.79658
  constraint.swing_descent: -6.75613
  constraint.impact_friction+: -0.6588
  constraint.impact_friction-: -0.327374
  constraint.liftoff: -0.268268
  constraint.speed_min: -1.19521
