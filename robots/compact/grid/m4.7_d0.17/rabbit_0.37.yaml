format: rcbf-gait-1
model:
  file: models/compact.urdf
  load_mass: 4.7000000000000002
  load_position: 0.17000000000000001
  rotor_inertia: false
  femur_length: 0.29999999999999999
  tibia_length: 0.35999999999999999
phase:
  theta_plus: -0.27627249372179347
  theta_minus: 0.29346746488497094
bezier:
  degree: 5
  coefficients:
    q31: [-0.52895295843594559, -0.41248604503543329, -0.078223668801394794, -0.02525436800024463, -0.012415879456800845, 0.13486400649892288]
    q32: [0.13486400649892288, 0.11986730038090393, 0.55342413888590603, -0.80610649792907707, -0.94208972300723948, -0.52895295843594559]
    q41: [0.20379788109713762, 0.18959905434877611, 8.9374046578297448e-19, 6.7164893118323727e-20, 0.0018918871681385214, 0.031381691885273004]
    q42: [0.031381691885273004, 0.22289229921846948, 1.9378814980944412e-17, 1.372052531975344, 1.0735157205680101, 0.20379788109713762]
properties:
  dtheta_plus: 1.046490214934038
  step_length: 0.36999999999999994
  step_duration: 0.88925123006560602
  speed: 0.41608039155897775
  max_abs_torque: 18.045441322799469
  min_normal_force_mg: 0.68092451305151669
  max_friction_ratio: 0.43847363162635045
  swing_clearance_mid: 0.049305967128563777
  cost_of_transport: 0.094770291231809786
  torque_cost: 155.14959689451879
  zero_dynamics_eigenvalue: 0.63275467055967238
  impact_friction_ratio: 0.30175696458500961
  liftoff_velocity: 0.36627492932897204
provenance:
  command: rcbf robot init --model models/compact.urdf --out robots/compact --adaptive (load 4.7 kg at 0.17 m) (step 0.37 m, degree 5, started from the neighbouring load's rabbit_0.37.yaml)
  rcbf_version: 0.1.0
  git: 635a951
  date: 2026-12-22T07:45:43Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 155.147
  max_constraint_violation: 6.95897e-06
  feasible: true
  evaluations: 569
  seconds: 0.229867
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
  constraint.periodicity: -6.95897e-06
  constraint.eigenvalue: -0.267245
  constraint.phase_velocity: -2.66162
  constraint.torque_q31: -0.985527
  constraint.torque_q32: -0.99049
  constraint.torque_q41: -0.994655
  constraint.torque_q42: -0.998856
  constraint.normal_force: -0.480921
  constraint.friction+: -0.109985
  constraint.friction-: -0.428197
  constraint.clearance: -2.58607e-06
  constraint.clearance_mid: -0.202585
  constraint.swing_descent: -2.19538
  constraint.impact_friction+: -0.863308
  constraint.impact_friction-: -0.285527
  constraint.liftoff: -0.234198
