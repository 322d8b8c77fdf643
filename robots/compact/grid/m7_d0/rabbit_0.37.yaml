format: rcbf-gait-1
model:
  file: models/compact.urdf
  load_mass: 7
  load_position: 0
  rotor_inertia: false
  femur_length: 0.29999999999999999
  tibia_length: 0.35999999999999999
phase:
  theta_plus: -0.27684356069002858
  theta_minus: 0.29282731783789351
bezier:
  degree: 5
  coefficients:
    q31: [-0.5682472154455831, -0.44259629663724187, -0.12792619977901404, -0.054339236163251953, -0.066755952341746388, 0.088755998552430077]
    q32: [0.088755998552430077, 0.10871004179922181, 0.51193120751001508, -0.82496852705100598, -0.99056687662486576, -0.5682472154455831]
    q41: [0.19776986144029293, 0.16994389650793004, 6.082022872992937e-20, 1.8881558512664014e-20, 0.036955801809072868, 0.037713690659210826]
    q42: [0.037713690659210826, 0.16747707248099117, 4.031489336454821e-17, 1.3609445385817582, 1.1145054712643077, 0.19776986144029293]
properties:
  dtheta_plus: 1.0765240684423381
  step_length: 0.37000000000000005
  step_duration: 0.8759142998303785
  speed: 0.42241575468245107
  max_abs_torque: 19.116346837940462
  min_normal_force_mg: 0.79273607138260793
  max_friction_ratio: 0.40867457470347923
  swing_clearance_mid: 0.049381784239409476
  cost_of_transport: 0.097889947817727072
  torque_cost: 158.81084908680822
  zero_dynamics_eigenvalue: 0.63775809259527527
  impact_friction_ratio: 0.30056084032236274
  liftoff_velocity: 0.37822857747159971
provenance:
  command: rcbf robot init --model models/compact.urdf --out robots/compact --adaptive (load 7 kg at 0 m) (step 0.37 m, degree 5, started from the neighbouring load's rabbit_0.37.yaml)
  rcbf_version: 0.1.0
  git: 635a951
  date: 2026-12-22T07:45:37Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 158.809
  max_constraint_violation: 3.13444e-06
  feasible: true
  evaluations: 486
  seconds: 0.24005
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
  constraint.periodicity: -3.13444e-06
  constraint.eigenvalue: -0.262242
  constraint.phase_velocity: -2.85694
  constraint.torque_q31: -0.983758
  constraint.torque_q32: -0.990213
  constraint.torque_q41: -0.996039
  constraint.torque_q42: -0.998776
  constraint.normal_force: -0.592735
  constraint.friction+: -0.15167
  constraint.friction-: -0.437357
  constraint.clearance: 9.03152e-07
  constraint.clearance_mid: -0.204434
  constraint.swing_descent: -2.06493
  constraint.impact_friction+: -0.862448
  constraint.impact_friction-: -0.286766
  constraint.liftoff: -0.247699
