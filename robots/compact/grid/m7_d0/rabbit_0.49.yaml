format: rcbf-gait-1
model:
  file: models/compact.urdf
  load_mass: 7
  load_position: 0
  rotor_inertia: false
  femur_length: 0.29999999999999999
  tibia_length: 0.35999999999999999
phase:
  theta_plus: -0.3904596330633594
  theta_minus: 0.38272507744518425
bezier:
  degree: 5
  coefficients:
    q31: [-0.86535053837352138, -0.75395470520700703, -0.28181930380442444, -0.37780518225583215, -0.63232411517719234, -0.12560077728887931]
    q32: [-0.12560077728887931, 0.2973399236942561, 0.72108370084805107, -1.5, -1.3534566726140791, -0.86535053837352138]
    q41: [0.17600292279547514, 0.343024779007083, 0, 0, 0.67978305431631081, 0.23724551371695068]
    q42: [0.23724551371695068, -0.24675839472381833, 0, 1.6375876569264223, 0.92587048022158602, 0.17600292279547514]
properties:
  dtheta_plus: 1.6548673429886147
  step_length: 0.49500000000000005
  step_duration: 0.79735398048887329
  speed: 0.62080332212865597
  max_abs_torque: 40.237086341622351
  min_normal_force_mg: 0.84474742438080819
  max_friction_ratio: 0.39364663829424129
  swing_clearance_mid: 0.051132237519501966
  cost_of_transport: 0.18063745388111377
  torque_cost: 481.83085350432549
  zero_dynamics_eigenvalue: 0.65032121968886036
  impact_friction_ratio: 0.39367997471035832
  liftoff_velocity: 0.47046840558270753
provenance:
  command: rcbf robot init --model models/compact.urdf --out robots/compact --adaptive (load 7 kg at 0 m) (step 0.495 m, degree 5, started from the neighbouring load's rabbit_0.49.yaml)
  rcbf_version: 0.1.0
  git: 635a951
  date: 2026-12-22T07:45:39Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 481.828
  max_constraint_violation: 3.30301e-06
  feasible: true
  evaluations: 480
  seconds: 0.306198
  nlopt_status: 3
  settings.step_length: 0.495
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
  constraint.periodicity: -3.30301e-06
  constraint.eigenvalue: -0.249679
  constraint.phase_velocity: -7.5783
  constraint.torque_q31: -0.928043
  constraint.torque_q32: -0.986192
  constraint.torque_q41: -0.980934
  constraint.torque_q42: -0.995869
  constraint.normal_force: -0.644746
  constraint.friction+: -0.174317
  constraint.friction-: -0.268254
  constraint.clearance: 6.94155e-07
  constraint.clearance_mid: -0.247128
  constraint.swing_descent: -1.68041
  constraint.impact_friction+: -0.92461
  constraint.impact_friction-: -0.191979
  constraint.liftoff: -0.198672
