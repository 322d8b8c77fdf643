format: rcbf-gait-1
model:
  file: models/compact.urdf
  load_mass: 2.3000000000000003
  load_position: 0.33000000000000002
  rotor_inertia: false
  femur_length: 0.29999999999999999
  tibia_length: 0.35999999999999999
phase:
  theta_plus: -0.23935849789856281
  theta_minus: 0.26517786464664422
bezier:
  degree: 5
  coefficients:
    q31: [-0.4443656463434581, -0.25171893670188172, -0.025664300433066081, -0.012608289166142157, 0.041475717465887178, 0.16525495881784008]
    q32: [0.16525495881784008, 0.15892789538586197, 0.39214756842507964, -0.97315141296997931, -0.89413125905420832, -0.4443656463434581]
    q41: [0.23536115637293639, 0.083598007761834542, 4.0752906397587022e-19, 8.2806836033670303e-17, 1.8533098587065068e-20, 0.042796457629161823]
    q42: [0.042796457629161823, 0.22258439638610067, 0.27284827763576974, 1.8, 1.234861553145733, 0.23536115637293639]
properties:
  dtheta_plus: 1.0285956483732812
  step_length: 0.32833333333333331
  step_duration: 0.79726105741470543
  speed: 0.41182662852996538
  max_abs_torque: 12.72724768356238
  min_normal_force_mg: 0.74759431270894683
  max_friction_ratio: 0.36752303393082592
  swing_clearance_mid: 0.079151200817148826
  cost_of_transport: 0.10628375359141128
  torque_cost: 91.626089353406144
  zero_dynamics_eigenvalue: 0.65952681083934439
  impact_friction_ratio: 0.2786972613673791
  liftoff_velocity: 0.37607135510556311
provenance:
  command: rcbf robot init --model models/compact.urdf --out robots/compact --adaptive (load 2.3 kg at 0.33 m) (step 0.328333 m, degree 5, started from the neighbouring load's rabbit_0.33.yaml)
  rcbf_version: 0.1.0
  git: 635a951
  date: 2026-12-22T07:45:47Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 91.6238
  max_constraint_violation: 9.49599e-06
  feasible: true
  evaluations: 551
  seconds: 0.179111
  nlopt_status: 3
  settings.step_length: 0.328333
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
  constraint.periodicity: -9.49599e-06
  constraint.eigenvalue: -0.240473
  constraint.phase_velocity: -2.96027
  constraint.torque_q31: -0.992801
  constraint.torque_q32: -0.993795
  constraint.torque_q41: -0.997233
  constraint.torque_q42: -0.997606
  constraint.normal_force: -0.547591
  constraint.friction+: -0.173796
  constraint.friction-: -0.396301
  constraint.clearance: 4.03098e-07
  constraint.clearance_mid: -0.930517
  constraint.swing_descent: -2.98102
  constraint.impact_friction+: -0.84644
  constraint.impact_friction-: -0.309507
  constraint.liftoff: -0.253799
