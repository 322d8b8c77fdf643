format: rcbf-gait-1
model:
  file: models/compact.urdf
  load_mass: 2.3000000000000003
  load_position: 0.33000000000000002
  rotor_inertia: false
  femur_length: 0.29999999999999999
  tibia_length: 0.35999999999999999
phase:
  theta_plus: -0.31044464499884739
  theta_minus: 0.32556143455570258
bezier:
  degree: 5
  coefficients:
    q31: [-0.61686921470013001, -0.58262541997460737, -0.12121904351782081, -0.043234038054243494, -0.045476260958170527, 0.11326287039832958]
    q32: [0.11326287039832958, 0.056031216664103302, 0.63987374438880262, -0.78671401764154181, -1.0031245542806548, -0.61686921470013001]
    q41: [0.20240165197860346, 0.32317265636368719, 2.3360109894089535e-16, 0, 1.0166957641717048e-16, 0.029894461640264988]
    q42: [0.029894461640264988, 0.27789645839467014, 0, 1.2768108386068373, 0.99462203651864811, 0.20240165197860346]
properties:
  dtheta_plus: 1.0577984936886207
  step_length: 0.41166666666666663
  step_duration: 0.93900526527276595
  speed: 0.43840719737293921
  max_abs_torque: 22.557866507852214
  min_normal_force_mg: 0.52833070338428956
  max_friction_ratio: 0.55687380126499686
  swing_clearance_mid: 0.051043425835477496
  cost_of_transport: 0.095586346925757126
  torque_cost: 229.54398870283856
  zero_dynamics_eigenvalue: 0.58127630157589649
  impact_friction_ratio: 0.32952456711333417
  liftoff_velocity: 0.37455621776681258
provenance:
  command: rcbf robot init --model models/compact.urdf --out robots/compact --adaptive (load 2.3 kg at 0.33 m) (step 0.411667 m, degree 5, started from the neighbouring load's rabbit_0.41.yaml)
  rcbf_version: 0.1.0
  git: 635a951
  date: 2026-12-22T07:45:47Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 229.542
  max_constraint_violation: 4.27387e-06
  feasible: true
  evaluations: 599
  seconds: 0.187979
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
  constraint.periodicity: -4.27387e-06
  constraint.eigenvalue: -0.318724
  constraint.phase_velocity: -2.87391
  constraint.torque_q31: -0.977384
  constraint.torque_q32: -0.985444
  constraint.torque_q41: -0.991316
  constraint.torque_q42: -0.999503
  constraint.normal_force: -0.328328
  constraint.friction+: -0.0227837
  constraint.friction-: -0.393871
  constraint.clearance: 1.03243e-06
  constraint.clearance_mid: -0.244962
  constraint.swing_descent: -2.16919
  constraint.impact_friction+: -0.882828
  constraint.impact_friction-: -0.256888
  constraint.liftoff: -0.218387
