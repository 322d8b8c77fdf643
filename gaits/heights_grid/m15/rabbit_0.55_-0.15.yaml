format: rcbf-gait-1
model:
  file: models/rabbit.yaml
  load_mass: 15
  load_position: 0.23999999999999999
  rotor_inertia: false
  femur_length: 0.40000000000000002
  tibia_length: 0.40000000000000002
phase:
  theta_plus: -0.1529630688761866
  theta_minus: 0.5903452017063483
bezier:
  degree: 5
  coefficients:
    q31: [-0.12298289607763106, 0.096999333037612837, 0.051682393942469602, 0.30140874658534234, 0.33366553568574736, 0.40314206059717295]
    q32: [0.40314206059717295, 0.28537149268436374, -0.40821172486303248, -0.62730268670790756, -0.46912050361540325, -0.12298289607763106]
    q41: [0.1199218591604907, -0.058164436783856022, 1.362248289242691e-16, 1.987775101610925e-17, 0.32045942374312536, 0.55428848697595245]
    q42: [0.55428848697595245, 0.95907091828583046, 1.8, 1.8, 1.1980207126977644, 0.1199218591604907]
properties:
  dtheta_plus: 1.1206869707073017
  step_length: 0.55000000000000004
  step_height: -0.14999999999999999
  step_duration: 0.60851895954509705
  speed: 0.90383379412065767
  max_abs_torque: 31.917478774050856
  min_normal_force_mg: 0.1987327477811946
  max_friction_ratio: 0.3562214482806928
  swing_clearance_mid: 0.23703958419068388
  cost_of_transport: 0.20136279239117316
  torque_cost: 132.81875147440823
  zero_dynamics_eigenvalue: 0.31930159096481009
  impact_friction_ratio: 0.24167363681338958
  liftoff_velocity: 0.77606249427223506
provenance:
  command: rcbf gait library --clearance-floor 0.06 --descent-rate 0.1 --speed-min 0.3 --friction 0.5 --torso-max 0.6 --reach-r1 0.5 --step-first 0.35 --step-spacing 0.05 --step-count 7 --max-seconds 60 --height-min -0.2 --height-max 0.2 --height-spacing 0.05 --out gaits/heights_grid/m15 --fallback gaits/heights_grid/m10 (step 0.55 m, height -0.15 m, degree 5, started from rabbit_0.55_-0.10.yaml)
  rcbf_version: 0.1.0
  git: 62c4aaf-dirty
  date: 2026-12-22T10:58:33Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 132.818
  max_constraint_violation: 9.79438e-06
  feasible: true
  evaluations: 546
  seconds: 0.0868034
  nlopt_status: 3
  settings.step_length: 0.55
  settings.step_height: -0.15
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
  constraint.periodicity: -9.79438e-06
  constraint.eigenvalue: -0.580698
  constraint.phase_velocity: -17.2132
  constraint.torque_q31: -0.99723
  constraint.torque_q32: -0.993574
  constraint.torque_q41: -0.992183
  constraint.torque_q42: -0.954723
  constraint.normal_force: 7.4558e-06
  constraint.friction+: -0.0461708
  constraint.friction-: -0.139712
  constraint.torso: -0.850098
  constraint.reach: -0.4
  constraint.clearance: -4.62585e-07
  constraint.corner_previous_front: -0.0921647
  constraint.corner_current_front: -3.68168
  constraint.clearance_mid: -3.74079
  constraint.swing_descent: -4.54363
  constraint.impact_friction+: -0.720919
  constraint.impact_friction-: -0.251098
  constraint.liftoff: -0.307692
  constraint.speed_min: -2.0128
