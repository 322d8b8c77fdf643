format: rcbf-gait-1
model:
  file: models/compact.urdf
  load_mass: 2.3000000000000003
  load_position: 0
  rotor_inertia: false
  femur_length: 0.29999999999999999
  tibia_length: 0.35999999999999999
phase:
  theta_plus: -0.27571930629198615
  theta_minus: 0.29413595848729956
bezier:
  degree: 5
  coefficients:
    q31: [-0.55329535337097968, -0.44199334195416751, -0.11893754620777322, -0.038006045268765255, -0.028216931928656722, 0.11311700894669599]
    q32: [0.11311700894669599, 0.10702677223763879, 0.48511145525895055, -0.83153138689885087, -0.94753645265233499, -0.55329535337097968]
    q41: [0.21120159399593055, 0.20319101063887074, 0, 8.078980731704592e-21, 0.010724471012242045, 0.034245141100031448]
    q42: [0.034245141100031448, 0.20622864575596256, 0, 1.4182256178663293, 1.0707178118442198, 0.21120159399593055]
properties:
  dtheta_plus: 1.0684750604808186
  step_length: 0.37
  step_duration: 0.84774278092761901
  speed: 0.43645314159459758
  max_abs_torque: 17.562379955815921
  min_normal_force_mg: 0.66902079564395578
  max_friction_ratio: 0.4318230372900716
  swing_clearance_mid: 0.049981027946415235
  cost_of_transport: 0.090281858007821042
  torque_cost: 140.07324825583837
  zero_dynamics_eigenvalue: 0.62963006267381694
  impact_friction_ratio: 0.30597823603001728
  liftoff_velocity: 0.3720254291642684
provenance:
  command: rcbf robot init --model models/compact.urdf --out robots/compact --adaptive (load 2.3 kg at 0 m) (step 0.37 m, degree 5, started from the neighbouring load's rabbit_0.37.yaml)
  rcbf_version: 0.1.0
  git: 635a951
  date: 2026-12-22T07:45:35Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 140.072
  max_constraint_violation: 3.53987e-06
  feasible: true
  evaluations: 503
  seconds: 0.16629
  nlopt_status: 3
  settings.step_length: 0.37
  settings.speed: free
  settings.degree: 5
  settings.torque_limit: 150
  settings.min_normal_fraction: 0.2
  settings.friction: 0.6
  settings.clearance_mid: 0.041
  settings.clearance_floor: 0.049
  settings.max_eigenvalue: 0.9
  settings.samples: 26
  settings.steps: 100
  settings.final_steps: 400
  settings.final_samples: 201
  constraint.periodicity: -3.53987e-06
  constraint.eigenvalue: -0.27037
  constraint.phase_velocity: -3.33289
  constraint.torque_q31: -0.986292
  constraint.torque_q32: -0.992087
  constraint.torque_q41: -0.995493
  constraint.torque_q42: -0.999127
  constraint.normal_force: -0.469019
  constraint.friction+: -0.112513
  constraint.friction-: -0.396726
  constraint.clearance: 6.60581e-07
  constraint.clearance_mid: -0.219049
  constraint.swing_descent: -2.19638
  constraint.impact_friction+: -0.866331
  constraint.impact_friction-: -0.281155
  constraint.liftoff: -0.239023
