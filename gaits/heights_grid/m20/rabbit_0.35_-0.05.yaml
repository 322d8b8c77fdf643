format: rcbf-gait-1
model:
  file: models/rabbit.yaml
  load_mass: 20
  load_position: 0.23999999999999999
  rotor_inertia: false
  femur_length: 0.40000000000000002
  tibia_length: 0.40000000000000002
phase:
  theta_plus: -0.14078443659247319
  theta_minus: 0.31099969653297099
bezier:
  degree: 5
  coefficients:
    q31: [-0.16093370552993058, 0.053483835438922461, 0.068506480942679776, 0.022003656474900959, 0.13391161845025085, 0.11958270399340629]
    q32: [0.11958270399340629, -0.010499237413466728, -0.4220307276794904, -0.90921959035759703, -0.47714671977218365, -0.16093370552993058]
    q41: [0.13080591727975915, -0.078977315027458667, 4.6057416506952581e-21, 8.4173899133396096e-21, 0.16843007249478037, 0.47334136448397379]
    q42: [0.47334136448397379, 0.91852768351784986, 1.7729769700845843, 1.7985937712434072, 0.93906302266000596, 0.13080591727975915]
properties:
  dtheta_plus: 0.86954615358125276
  step_length: 0.34999999999999998
  step_height: -0.050000000000000003
  step_duration: 0.59078184775318587
  speed: 0.59243526410144776
  max_abs_torque: 15.872894642465708
  min_normal_force_mg: 0.19999330964492795
  max_friction_ratio: 0.34245284064537168
  swing_clearance_mid: 0.20782826458119116
  cost_of_transport: 0.163769398032372
  torque_cost: 78.515144107611334
  zero_dynamics_eigenvalue: 0.47995905170850167
  impact_friction_ratio: 0.21446097309845938
  liftoff_velocity: 0.7001592308028578
provenance:
  command: rcbf gait library --clearance-floor 0.06 --descent-rate 0.1 --speed-min 0.3 --friction 0.5 --torso-max 0.6 --step-first 0.35 --step-spacing 0.05 --step-count 7 --max-seconds 60 --height-min -0.2 --height-max 0.2 --height-spacing 0.05 --out gaits/heights_grid/m20 (step 0.35 m, height -0.05 m, degree 5, started from rabbit_0.35.yaml)
  rcbf_version: 0.1.0
  git: 5f7d850-dirty
  date: 2026-12-22T10:33:42Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 78.5152
  max_constraint_violation: 6.37295e-06
  feasible: true
  evaluations: 4301
  seconds: 0.710903
  nlopt_status: 3
  settings.step_length: 0.35
  settings.step_height: -0.05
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
  constraint.periodicity: 3.29554e-07
  constraint.eigenvalue: -0.420041
  constraint.phase_velocity: -6.73111
  constraint.torque_q31: -0.998966
  constraint.torque_q32: -0.988802
  constraint.torque_q41: -0.998503
  constraint.torque_q42: -0.995324
  constraint.normal_force: 6.37295e-06
  constraint.friction+: -0.032826
  constraint.friction-: -0.167168
  constraint.torso: -0.917931
  constraint.clearance: 2.78261e-07
  constraint.corner_previous_front: -0.487803
  constraint.corner_current_front: -2.94751
  constraint.clearance_mid: -3.15657
  constraint.swing_descent: -5.02614
  constraint.impact_friction+: -0.698577
  constraint.impact_friction-: -0.279191
  constraint.liftoff: -0.459381
  constraint.speed_min: -0.974783
