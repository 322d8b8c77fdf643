format: rcbf-gait-1
model:
  file: models/rabbit.yaml
  load_mass: 15
  load_position: 0.23999999999999999
  rotor_inertia: false
  femur_length: 0.40000000000000002
  tibia_length: 0.40000000000000002
phase:
  theta_plus: -0.33529632888686456
  theta_minus: 0.37129279810478955
bezier:
  degree: 5
  coefficients:
    q31: [-0.7413768396060294, -0.74457596947434335, -0.14476585232674347, 0.15814205031102374, -0.071704295374517987, 0.11873914343630831]
    q32: [0.11873914343630831, -0.0086824848310560754, 0.14553756030543394, -0.46779331603607388, -1.2828489731346053, -0.7413768396060294]
    q41: [0.32570380322073017, 0.30351744949692389, 8.6338068313630834e-18, 1.7430561625954213e-17, 0, 0.018650091119362937]
    q42: [0.018650091119362937, 0.19109580113586, 1.4120235162296577, 1.3413579677938787, 1.6558945871822568, 0.32570380322073017]
properties:
  dtheta_plus: 0.87403642004781346
  step_length: 0.55000000000000004
  step_duration: 1.1906925898694021
  speed: 0.46191603498626405
  max_abs_torque: 50.203545986456504
  min_normal_force_mg: 0.5892732771562359
  max_friction_ratio: 0.49999997941951457
  swing_clearance_mid: 0.18047910210254842
  cost_of_transport: 0.23522694011137094
  torque_cost: 808.03134403835691
  zero_dynamics_eigenvalue: 0.51106185394296499
  impact_friction_ratio: 0.41111635191049939
  liftoff_velocity: 0.44453023596274499
provenance:
  command: rcbf gait library --clearance-floor 0.06 --descent-rate 0.1 --speed-min 0.3 --friction 0.5 --torso-max 0.6 --step-first 0.35 --step-spacing 0.05 --step-count 7 --max-seconds 60 --height-min -0.2 --height-max 0.2 --height-spacing 0.05 --out gaits/heights_grid/m15 (step 0.55 m, degree 5, started from rabbit_0.50.yaml)
  rcbf_version: 0.1.0
  git: 5f7d850-dirty
  date: 2026-12-22T10:33:16Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 808.029
  max_constraint_violation: 2.30327e-06
  feasible: true
  evaluations: 5290
  seconds: 1.2941
  nlopt_status: 3
  settings.step_length: 0.55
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
  constraint.periodicity: -2.30327e-06
  constraint.eigenvalue: -0.388938
  constraint.phase_velocity: -1.79428
  constraint.torque_q31: -0.926641
  constraint.torque_q32: -0.887982
  constraint.torque_q41: -0.994196
  constraint.torque_q42: -0.94339
  constraint.normal_force: -0.389272
  constraint.friction+: 2.96428e-07
  constraint.friction-: -0.419056
  constraint.torso: -0.532903
  constraint.clearance: -0.139572
  constraint.clearance_mid: -2.60958
  constraint.swing_descent: -4.32486
  constraint.impact_friction+: -0.842682
  constraint.impact_friction-: -0.0822075
  constraint.liftoff: -0.270439
  constraint.speed_min: -0.53974
