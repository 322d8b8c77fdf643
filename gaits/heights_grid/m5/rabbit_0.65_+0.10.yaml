format: rcbf-gait-1
model:
  file: models/rabbit.yaml
  load_mass: 5
  load_position: 0.23999999999999999
  rotor_inertia: false
  femur_length: 0.40000000000000002
  tibia_length: 0.40000000000000002
phase:
  theta_plus: -0.47910175104212238
  theta_minus: 0.41832166281978478
bezier:
  degree: 5
  coefficients:
    q31: [-1.3541841117844831, -1.7304227250184301, -0.99476595020394287, 0.4633578689279112, -0.49775083631648659, -0.060805846982075806]
    q32: [-0.060805846982075806, 0.33448510852171714, 0.19119749932639604, -1.4965684891338231, -1.5, -1.3541841117844831]
    q41: [0.96950124441562169, 1.334238548286808, 0, 8.9667754829287488e-17, 1.2464879325826685, 0.17759154253462156]
    q42: [0.17759154253462156, -1.0241456575592935, 1.8, 1.8, 1.7999999999999998, 0.96950124441562169]
properties:
  dtheta_plus: 1.1262221660020681
  step_length: 0.65000000000000002
  step_height: 0.10000000000000001
  step_duration: 1.2044851584777978
  speed: 0.53964965481306215
  max_abs_torque: 122.41153655264804
  min_normal_force_mg: 0.20000009378336236
  max_friction_ratio: 0.46263469375287153
  swing_clearance_mid: 0.1708606838065132
  cost_of_transport: 0.52578535065688869
  torque_cost: 4806.5807093109588
  zero_dynamics_eigenvalue: 0.53124770204774285
  impact_friction_ratio: 0.38407783188673944
  liftoff_velocity: 0.085290194608980324
provenance:
  command: rcbf gait library --clearance-floor 0.06 --descent-rate 0.1 --speed-min 0.3 --friction 0.5 --torso-max 0.6 --step-first 0.3 --step-spacing 0.05 --step-count 8 --max-seconds 60 --height-min -0.2 --height-max 0.2 --height-spacing 0.05 --out gaits/heights_grid/m5 (step 0.65 m, height 0.1 m, degree 5, started from rabbit_0.65_+0.05.yaml)
  rcbf_version: 0.1.0
  git: 5f7d850-dirty
  date: 2026-12-22T10:32:40Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 4806.58
  max_constraint_violation: 8.65822e-07
  feasible: true
  evaluations: 1701
  seconds: 0.432904
  nlopt_status: 3
  settings.step_length: 0.65
  settings.step_height: 0.1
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
  constraint.periodicity: -8.65822e-07
  constraint.eigenvalue: -0.368752
  constraint.phase_velocity: -3.6298
  constraint.torque_q31: -0.77897
  constraint.torque_q32: -0.840727
  constraint.torque_q41: -0.334017
  constraint.torque_q42: -0.920105
  constraint.normal_force: 7.2169e-07
  constraint.friction+: -0.174815
  constraint.friction-: -0.0251844
  constraint.torso: 3.66303e-08
  constraint.clearance: 9.62276e-09
  constraint.corner_current_back: -3.30064
  constraint.corner_target_near: 2.88869e-08
  constraint.clearance_mid: -2.41721
  constraint.swing_descent: -8.09772
  constraint.impact_friction+: -0.825299
  constraint.impact_friction-: -0.108215
  constraint.liftoff: -0.0659848
  constraint.speed_min: -0.798848
