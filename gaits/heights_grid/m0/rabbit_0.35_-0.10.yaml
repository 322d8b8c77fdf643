format: rcbf-gait-1
model:
  file: models/rabbit.yaml
  load_mass: 0
  rotor_inertia: false
  femur_length: 0.40000000000000002
  tibia_length: 0.40000000000000002
phase:
  theta_plus: -0.1144212274273534
  theta_minus: 0.35754100620178703
bezier:
  degree: 5
  coefficients:
    q31: [-0.068104506643750215, 0.11805420586687888, 0.10726533458611882, 0.28470351361185681, 0.13962390820033133, 0.081281341143319183]
    q32: [0.081281341143319183, -0.051163674752982516, -0.48513081150153048, -0.55596712715413166, -0.27568021667091813, -0.068104506643750215]
    q41: [0.13632907256643742, -0.060124579213495261, 3.0388101076136076e-17, 5.4612555153339421e-17, 0.46714437749430698, 0.78148184425057943]
    q42: [0.78148184425057943, 1.1768380433464694, 1.7999999999999998, 1.8, 0.81962828654281761, 0.13632907256643742]
properties:
  dtheta_plus: 0.76421214675057469
  step_length: 0.34999999999999998
  step_height: -0.10000000000000001
  step_duration: 0.60076944809220334
  speed: 0.58258621691142254
  max_abs_torque: 16.343428311446377
  min_normal_force_mg: 0.19998182773564802
  max_friction_ratio: 0.31879271998925385
  swing_clearance_mid: 0.22001186542454979
  cost_of_transport: 0.159745906369471
  torque_cost: 81.113440638805145
  zero_dynamics_eigenvalue: 0.34380624415421568
  impact_friction_ratio: 0.21137257929579437
  liftoff_velocity: 0.71975884379871669
provenance:
  command: rcbf gait library --clearance-floor 0.06 --descent-rate 0.1 --speed-min 0.3 --friction 0.5 --torso-max 0.6 --step-first 0.3 --step-spacing 0.05 --step-count 8 --max-seconds 60 --height-min -0.2 --height-max 0.2 --height-spacing 0.05 --out gaits/heights_grid/m0 (step 0.35 m, height -0.1 m, degree 5, started from rabbit_0.35_-0.05.yaml)
  rcbf_version: 0.1.0
  git: 5f7d850-dirty
  date: 2026-12-22T10:31:47Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 81.1127
  max_constraint_violation: 8.37251e-06
  feasible: true
  evaluations: 833
  seconds: 0.197317
  nlopt_status: 3
  settings.step_length: 0.35
  settings.step_height: -0.1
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
  constraint.periodicity: -8.37251e-06
  constraint.eigenvalue: -0.556194
  constraint.phase_velocity: -6.96166
  constraint.torque_q31: -0.99826
  constraint.torque_q32: -0.997418
  constraint.torque_q41: -0.988129
  constraint.torque_q42: -0.996538
  constraint.normal_force: 2.42417e-06
  constraint.friction+: -0.0580314
  constraint.friction-: -0.141966
  constraint.torso: -0.809198
  constraint.clearance: -4.21835e-07
  constraint.corner_previous_front: -0.30303
  constraint.corner_current_front: -2.84892
  constraint.clearance_mid: -3.40024
  constraint.swing_descent: -6.9635
  constraint.impact_friction+: -0.695995
  constraint.impact_friction-: -0.282388
  constraint.liftoff: -0.439839
  constraint.speed_min: -0.941968
