format: rcbf-gait-1
model:
  file: models/compact.urdf
  load_mass: 7
  load_position: 0.33000000000000002
  rotor_inertia: false
  femur_length: 0.29999999999999999
  tibia_length: 0.35999999999999999
phase:
  theta_plus: -0.31152230508421419
  theta_minus: 0.32422232240528048
bezier:
  degree: 5
  coefficients:
    q31: [-0.57779047490229862, -0.5324295340400268, -0.048529876183285976, -0.046016654497410527, -0.030184555674978932, 0.14355850314427523]
    q32: [0.14355850314427523, 0.080045012627917356, 0.80575350723225125, -0.79493202191583001, -0.9946136957644347, -0.57779047490229862]
    q41: [0.18571669749484149, 0.29647286165234876, 1.4799232599485047e-16, 0, 0, 0.028819489057903987]
    q42: [0.028819489057903987, 0.29793940635418931, 0, 1.2498809362071002, 0.9918272100368889, 0.18571669749484149]
properties:
  dtheta_plus: 1.0300030880973681
  step_length: 0.41166666666666663
  step_duration: 1.0188482733294486
  speed: 0.40405100292450769
  max_abs_torque: 24.507091171424076
  min_normal_force_mg: 0.55142536809679088
  max_friction_ratio: 0.5680667069725347
  swing_clearance_mid: 0.053935458809749426
  cost_of_transport: 0.10645776253819421
  torque_cost: 288.1479556258065
  zero_dynamics_eigenvalue: 0.58601228072420064
  impact_friction_ratio: 0.32442167308195385
  liftoff_velocity: 0.36946875787376166
provenance:
  command: rcbf robot init --model models/compact.urdf --out robots/compact --adaptive (load 7 kg at 0.33 m) (step 0.411667 m, degree 5, started from the neighbouring load's rabbit_0.41.yaml)
  rcbf_version: 0.1.0
  git: 635a951
  date: 2026-12-22T07:45:49Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 288.145
  max_constraint_violation: 4.68647e-06
  feasible: true
  evaluations: 498
  seconds: 0.165624
  nlopt_status: 3
  settings.step_length: 0.411667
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
  constraint.periodicity: -4.68647e-06
  constraint.eigenvalue: -0.313988
  constraint.phase_velocity: -1.78865
  constraint.torque_q31: -0.973306
  constraint.torque_q32: -0.981112
  constraint.torque_q41: -0.98946
  constraint.torque_q42: -0.999119
  constraint.normal_force: -0.351422
  constraint.friction+: -0.0176071
  constraint.friction-: -0.457431
  constraint.clearance: 9.00389e-07
  constraint.clearance_mid: -0.315499
  constraint.swing_descent: -2.15756
  constraint.impact_friction+: -0.879306
  constraint.impact_friction-: -0.262129
  constraint.liftoff: -0.211456
