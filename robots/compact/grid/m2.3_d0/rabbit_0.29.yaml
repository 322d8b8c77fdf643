format: rcbf-gait-1
model:
  file: models/compact.urdf
  load_mass: 2.3000000000000003
  load_position: 0
  rotor_inertia: false
  femur_length: 0.29999999999999999
  tibia_length: 0.35999999999999999
phase:
  theta_plus: -0.20391965843451487
  theta_minus: 0.23570700117135551
bezier:
  degree: 5
  coefficients:
    q31: [-0.37119036796929999, -0.135823025241851, -7.809302567119229e-05, 0.014910627536793912, 0.077873502072242001, 0.16621526452781282]
    q32: [0.16621526452781282, 0.15885269488682138, -0.15082618255095873, -0.94034039719899776, -0.8353838866107014, -0.37119036796929999]
    q41: [0.24904448695693451, 0.008162146376406304, 1.5961517747451828e-19, 0.0061898293932899934, 1.0782870239156023e-16, 0.069887721314248488]
    q42: [0.069887721314248488, 0.24376871076123807, 1.541025665161877, 1.7999999999999998, 1.3267532967870574, 0.24904448695693451]
properties:
  dtheta_plus: 1.0037016993646009
  step_length: 0.28666666666666674
  step_duration: 0.69708082957865469
  speed: 0.41123877533677156
  max_abs_torque: 11.152963216027201
  min_normal_force_mg: 0.71377329443156001
  max_friction_ratio: 0.31762406237741481
  swing_clearance_mid: 0.15438630730453404
  cost_of_transport: 0.11729867530542475
  torque_cost: 61.944377299567655
  zero_dynamics_eigenvalue: 0.69249480129861107
  impact_friction_ratio: 0.25215393983611389
  liftoff_velocity: 0.39055422738284751
provenance:
  command: rcbf robot init --model models/compact.urdf --out robots/compact --adaptive (load 2.3 kg at 0 m) (step 0.286667 m, degree 5, started from the neighbouring load's rabbit_0.29.yaml)
  rcbf_version: 0.1.0
  git: 635a951
  date: 2026-12-22T07:45:35Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 61.9429
  max_constraint_violation: 9.24279e-06
  feasible: true
  evaluations: 556
  seconds: 0.177654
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
  constraint.periodicity: -9.24279e-06
  constraint.eigenvalue: -0.207505
  constraint.phase_velocity: -3.64422
  constraint.torque_q31: -0.995908
  constraint.torque_q32: -0.997967
  constraint.torque_q41: -0.998625
  constraint.torque_q42: -0.994471
  constraint.normal_force: -0.513765
  constraint.friction+: -0.234918
  constraint.friction-: -0.343337
  constraint.clearance: -3.11701e-07
  constraint.clearance_mid: -2.76552
  constraint.swing_descent: -3.93829
  constraint.impact_friction+: -0.82629
  constraint.impact_friction-: -0.337289
  constraint.liftoff: -0.289269
