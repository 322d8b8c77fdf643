format: rcbf-gait-1
model:
  file: models/rabbit.yaml
  load_mass: 10
  load_position: 0.23999999999999999
  rotor_inertia: false
  femur_length: 0.40000000000000002
  tibia_length: 0.40000000000000002
phase:
  theta_plus: -0.571029254490381
  theta_minus: 0.083431845358661633
bezier:
  degree: 5
  coefficients:
    q31: [-1.2320489646265571, -2.1317019507920159, -0.89537354057308116, 0.81702956892484691, 0.43430220109858836, -0.1307023507038903]
    q32: [-0.1307023507038903, -1.031199733934435, 0.91393408558560729, -1.4999999999673888, -1.4999999990516062, -1.2320489646265571]
    q41: [0.96165205977033907, 1.1162586783604944, 0, 5.2262159010163511e-11, 0, 0.06788103162309049]
    q42: [0.06788103162309049, 0.19546385524550736, 1.8, 1.8, 1.8, 0.96165205977033907]
properties:
  dtheta_plus: 0
  step_length: 0.44999999999999996
  step_height: 0.20000000000000001
  step_duration: 654461.09984904306
  speed: 6.8758861314109608e-07
  max_abs_torque: 731.8427285534533
  min_normal_force_mg: -1.2823409369778827
  max_friction_ratio: 132.81355907188291
  swing_clearance_mid: 0.18133681549519237
  cost_of_transport: 5.0457407805276713
  torque_cost: 125544758455.61447
  zero_dynamics_eigenvalue: 0.50506016505919638
  impact_friction_ratio: 0.0079744992315390444
  liftoff_velocity: 0
provenance:
  command: rcbf gait library --clearance-floor 0.06 --descent-rate 0.1 --speed-min 0.3 --friction 0.5 --torso-max 0.6 --step-first 0.3 --step-spacing 0.05 --step-count 8 --max-seconds 60 --height-min -0.2 --height-max 0.2 --height-spacing 0.05 --out gaits/heights_grid/m10 (step 0.45 m, height 0.2 m, degree 5, started from rabbit_0.45_+0.10.yaml)
  rcbf_version: 0.1.0
  git: 5f7d850-dirty
  date: 2026-12-22T10:32:57Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 1.24506e+11
  max_constraint_violation: 2955.22
  feasible: false
  evaluations: 342
  seconds: 0.106165
  nlopt_status: "stopped: nlopt roundoff-limited"
  settings.step_length: 0.45
  settings.step_height: 0.2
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
  constraint.periodicity: -1.12653
  constraint.eigenvalue: -0.39494
  constraint.phase_velocity: 2955.22
  constraint.torque_q31: 22.8042
  constraint.torque_q32: 7.90944
  constraint.torque_q41: 4.10731
  constraint.torque_q42: -0.725087
  constraint.normal_force: 1.42376
  constraint.friction+: -0.503506
  constraint.friction-: 3.16815
  constraint.torso: -0.0177482
  constraint.clearance: 0.239096
  constraint.corner_current_back: -4.321
  constraint.corner_target_near: -3.62181
  constraint.clearance_mid: -2.62674
  constraint.swing_descent: -24.6647
  constraint.impact_friction+: -0.49201
  constraint.impact_friction-: -0.507958
  constraint.liftoff: -0.21021
  constraint.speed_min: 0.999997
