format: rcbf-gait-1
model:
  file: models/rabbit.yaml
  load_mass: 10
  load_position: 0.23999999999999999
  rotor_inertia: false
  femur_length: 0.40000000000000002
  tibia_length: 0.40000000000000002
phase:
  theta_plus: -0.0086936131535349237
  theta_minus: 0.45998783121068676
bezier:
  degree: 5
  coefficients:
    q31: [0.2468589068890043, 0.38427326217469981, 0.63933486046466137, 0.48612431783887805, 0.37099206343183977, 0.2599872312106869]
    q32: [0.2599872312106869, 0.26382979188966965, 1.4999999999923512, -0.18147076384511424, -0.11481076200688003, 0.2468589068890043]
    q41: [0.28889495991492165, 0.04478772115866983, 0.42758317139069874, 0.84692206157476624, 1.0196223315567632, 1.2000012]
    q42: [1.2000012, 1.2037761491718841, 1.3750781664086404, 1.8, 1.1460310322613512, 0.28889495991492165]
properties:
  dtheta_plus: 1.1387744549832464
  step_length: 0.29999999999999993
  step_height: -0.20000000000000001
  step_duration: 0.27871889230241681
  speed: 1.0763533017865634
  max_abs_torque: 290.5470234042316
  min_normal_force_mg: -0.38969988297577823
  max_friction_ratio: 268.43263004172616
  swing_clearance_mid: 0.23597475158447551
  cost_of_transport: 3.9184272846453116
  torque_cost: 67248.965255536372
  zero_dynamics_eigenvalue: 0.61053310982976372
  impact_friction_ratio: 0.10242220822613014
  liftoff_velocity: 0.48736567514257972
provenance:
  command: rcbf gait library --clearance-floor 0.06 --descent-rate 0.1 --speed-min 0.3 --friction 0.5 --torso-max 0.6 --reach-r1 0.5 --touchdown-forward 0 --contact-pull-mass 200 --step-first 0.3 --step-spacing 0.05 --step-count 8 --max-seconds 60 --height-min -0.2 --height-max 0.2 --height-spacing 0.05 --out gaits/heights_grid_pull --loads 0,5,10,15,20 (load 10 kg) (step 0.3 m, height -0.2 m, degree 5, started from rabbit_0.30_-0.15.yaml)
  rcbf_version: 0.1.0
  git: 36f80cc-dirty
  date: 2026-12-22T13:41:01Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 23016.8
  max_constraint_violation: 0.832798
  feasible: false
  evaluations: 725
  seconds: 0.194259
  nlopt_status: 3
  settings.step_length: 0.3
  settings.step_height: -0.2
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
  constraint.periodicity: 0.832798
  constraint.eigenvalue: -0.289467
  constraint.phase_velocity: -9.33049
  constraint.torque_q31: 0.356482
  constraint.torque_q32: -0.127459
  constraint.torque_q41: -0.278609
  constraint.torque_q42: -0.944696
  constraint.normal_force: -0.524339
  constraint.friction+: -0.124298
  constraint.friction-: 0.118676
  constraint.torso: -0.0492509
  constraint.contact_pull: 0.416044
  constraint.reach: -0.4
  constraint.clearance: 0.00148762
  constraint.corner_previous_front: -1.7169
  constraint.corner_current_front: -1.46762
  constraint.clearance_mid: -3.7195
  constraint.swing_descent: -11.1255
  constraint.touchdown_forward: 0.00820404
  constraint.impact_friction+: -0.395509
  constraint.impact_friction-: -0.599287
  constraint.liftoff: -0.250495
  constraint.speed_min: -1.1439
