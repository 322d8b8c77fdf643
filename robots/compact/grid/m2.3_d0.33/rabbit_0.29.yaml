format: rcbf-gait-1
model:
  file: models/compact.urdf
  load_mass: 2.3000000000000003
  load_position: 0.33000000000000002
  rotor_inertia: false
  femur_length: 0.29999999999999999
  tibia_length: 0.35999999999999999
phase:
  theta_plus: -0.20396870661200284
  theta_minus: 0.23566790254431297
bezier:
  degree: 5
  coefficients:
    q31: [-0.36697746107503265, -0.13324467891255468, 0.0087386070468193754, 0.011749829974021129, 0.077453762689259548, 0.16956907475913488]
    q32: [0.16956907475913488, 0.15762334276311157, -0.11854688976229091, -0.95135016476874368, -0.82871406399428715, -0.36697746107503265]
    q41: [0.24923398676149275, 0.014049287092179868, 8.8099352161757087e-17, 4.6744643107565619e-05, 2.1180578891165283e-18, 0.071670533344142862]
    q42: [0.071670533344142862, 0.25689101874256648, 1.4898650783918386, 1.8, 1.3032486182903655, 0.24923398676149275]
properties:
  dtheta_plus: 0.99678252077895257
  step_length: 0.28666666666666668
  step_duration: 0.70938393099179886
  speed: 0.40410651290884797
  max_abs_torque: 11.322816377719185
  min_normal_force_mg: 0.73824100159342088
  max_friction_ratio: 0.32243049130096152
  swing_clearance_mid: 0.1504659332526273
  cost_of_transport: 0.11913353140914641
  torque_cost: 65.349943768729446
  zero_dynamics_eigenvalue: 0.69108095698231786
  impact_friction_ratio: 0.25128004963885725
  liftoff_velocity: 0.38761833661273443
provenance:
  command: rcbf robot init --model models/compact.urdf --out robots/compact --adaptive (load 2.3 kg at 0.33 m) (step 0.286667 m, degree 5, started from the neighbouring load's rabbit_0.29.yaml)
  rcbf_version: 0.1.0
  git: 635a951
  date: 2026-12-22T07:45:47Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 65.3484
  max_constraint_violation: 9.53796e-06
  feasible: true
  evaluations: 606
  seconds: 0.203873
  nlopt_status: 3
  settings.step_length: 0.286667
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
  constraint.periodicity: -9.53796e-06
  constraint.eigenvalue: -0.208919
  constraint.phase_velocity: -3.3527
  constraint.torque_q31: -0.995955
  constraint.torque_q32: -0.997473
  constraint.torque_q41: -0.998495
  constraint.torque_q42: -0.994302
  constraint.normal_force: -0.538233
  constraint.friction+: -0.223311
  constraint.friction-: -0.353814
  constraint.clearance: -1.02898e-06
  constraint.clearance_mid: -2.6699
  constraint.swing_descent: -3.92188
  constraint.impact_friction+: -0.825614
  constraint.impact_friction-: -0.338206
  constraint.liftoff: -0.281154
