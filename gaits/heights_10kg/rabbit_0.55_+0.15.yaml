format: rcbf-gait-1
model:
  file: models/rabbit.yaml
  load_mass: 10
  load_position: 0.23999999999999999
  rotor_inertia: false
  femur_length: 0.40000000000000002
  tibia_length: 0.40000000000000002
phase:
  theta_plus: -0.44723667329673422
  theta_minus: 0.33122644696005621
bezier:
  degree: 5
  coefficients:
    q31: [-1.6005067591318833, -2.6666733058282519, -1.2619536154365429, 0.19112627699256401, 0.36853371328525458, -0.30559107372498573]
    q32: [-0.30559107372498573, -1.2685098546014948, 1.3446148427464637, -1.1584617514610205, -1.4994489040966825, -1.6005067591318833]
    q41: [1.1505983042413168, 1.5112873098495587, 0.00014940490816214299, 0.17555563971567648, 8.7679469759499554e-05, 0.11769317394110225]
    q42: [0.11769317394110225, 0.28753371912744913, 1.7997526086260827, 1.1597727692007516, 1.8, 1.1505983042413168]
properties:
  dtheta_plus: 0.55582208447185455
  step_length: 0.54999999999999993
  step_height: 0.14999999999999999
  step_duration: 1.4638528283561358
  speed: 0.37572083022692515
  max_abs_torque: 113.80389895691592
  min_normal_force_mg: 0.7896197603994074
  max_friction_ratio: 0.4225214417513049
  swing_clearance_mid: 0.31638521203067949
  cost_of_transport: 0.83500866614120683
  torque_cost: 9443.948597712244
  zero_dynamics_eigenvalue: 0.37631670641939163
  impact_friction_ratio: 0.10145106174456335
  liftoff_velocity: 0.073768558357301006
provenance:
  command: rcbf gait library --clearance-floor 0.06 --descent-rate 0.1 --friction 0.5 --step-first 0.3 --step-spacing 0.05 --step-count 8 --max-seconds 60 --height-min -0.2 --height-max 0.2 --height-spacing 0.05 --out /tmp/heights_m10f (step 0.55 m, height 0.15 m, degree 5, started from rabbit_0.55_+0.10.yaml)
  rcbf_version: 0.1.0
  git: 1920049-dirty
  date: 2026-12-22T08:05:39Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 9443.95
  max_constraint_violation: 2.03941e-07
  feasible: true
  evaluations: 1734
  seconds: 0.42381
  nlopt_status: 3
  settings.step_length: 0.55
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
  constraint.periodicity: 2.03941e-07
  constraint.eigenvalue: -0.523683
  constraint.phase_velocity: -2.27979
  constraint.torque_q31: -0.690853
  constraint.torque_q32: -0.795764
  constraint.torque_q41: -0.427123
  constraint.torque_q42: -0.972653
  constraint.normal_force: -0.58962
  constraint.friction+: -0.276777
  constraint.friction-: -0.128484
  constraint.clearance: 1.11245e-07
  constraint.corner_current_back: -3.47204
  constraint.corner_target_near: -1.53859
  constraint.clearance_mid: -5.3277
  constraint.swing_descent: -16.3872
  constraint.impact_friction+: -0.396514
  constraint.impact_friction-: -0.59838
  constraint.liftoff: -0.104833
