format: rcbf-gait-1
model:
  file: models/compact.urdf
  load_mass: 0
  rotor_inertia: false
  femur_length: 0.29999999999999999
  tibia_length: 0.35999999999999999
phase:
  theta_plus: -0.30988280007422297
  theta_minus: 0.32629106551963111
bezier:
  degree: 5
  coefficients:
    q31: [-0.64864208519010147, -0.62007295620398784, -0.16912886257255949, -0.057015894337024281, -0.074501597337531242, 0.083518749564908235]
    q32: [0.083518749564908235, 0.041748237745718696, 0.54864013580787252, -0.81001896783514482, -1.017261864940276, -0.64864208519010147]
    q41: [0.21160132502958284, 0.33988298249437238, 0, 3.2045956312149555e-17, 0.017375774550866908, 0.035690442793691456]
    q42: [0.035690442793691456, 0.25280629746562261, 2.62099674652499e-16, 1.3089877344818828, 0.99082982638384443, 0.21160132502958284]
properties:
  dtheta_plus: 1.0815963021960702
  step_length: 0.41166666666666657
  step_duration: 0.89609538159724
  speed: 0.45940050034952051
  max_abs_torque: 22.129838743821047
  min_normal_force_mg: 0.5175977938580546
  max_friction_ratio: 0.54742693408352527
  swing_clearance_mid: 0.049981572650426742
  cost_of_transport: 0.091115291392024608
  torque_cost: 205.63944421641577
  zero_dynamics_eigenvalue: 0.57688917808351126
  impact_friction_ratio: 0.33276885871874795
  liftoff_velocity: 0.38011334497216942
provenance:
  command: rcbf robot init --model models/compact.urdf --out robots/compact --adaptive (load 0 kg at 0 m) (step 0.411667 m, degree 5, started from rabbit_0.45.yaml)
  rcbf_version: 0.1.0
  git: 635a951
  date: 2026-12-22T07:45:32Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 205.638
  max_constraint_violation: 4.0036e-06
  feasible: true
  evaluations: 768
  seconds: 0.239617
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
  constraint.periodicity: -4.0036e-06
  constraint.eigenvalue: -0.323111
  constraint.phase_velocity: -3.59389
  constraint.torque_q31: -0.978234
  constraint.torque_q32: -0.987778
  constraint.torque_q41: -0.992628
  constraint.torque_q42: -0.999641
  constraint.normal_force: -0.317596
  constraint.friction+: -0.0272107
  constraint.friction-: -0.362989
  constraint.clearance: 9.90033e-07
  constraint.clearance_mid: -0.219063
  constraint.swing_descent: -2.17534
  constraint.impact_friction+: -0.885052
  constraint.impact_friction-: -0.253561
  constraint.liftoff: -0.22161
