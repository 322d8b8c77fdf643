format: rcbf-gait-1
model:
  file: models/compact.urdf
  load_mass: 7
  load_position: 0.17000000000000001
  rotor_inertia: false
  femur_length: 0.29999999999999999
  tibia_length: 0.35999999999999999
phase:
  theta_plus: -0.2048811539132909
  theta_minus: 0.23460420146071415
bezier:
  degree: 5
  coefficients:
    q31: [-0.36411491952776986, -0.12035304920148787, 0.019153250096813939, 0.0025062396649028732, 0.069262838898829143, 0.17141425794913354]
    q32: [0.17141425794913354, 0.16891921838397486, -0.10601213841394724, -0.96099545520290508, -0.85896649844284045, -0.36411491952776986]
    q41: [0.23977061538053535, -0.0081195959534361983, 0, 0.0074587230787645292, 2.6828227549538265e-19, 0.063783962956898282]
    q42: [0.063783962956898282, 0.23756215544131182, 1.5527744589350367, 1.7999999999999998, 1.3593138866556245, 0.23977061538053535]
properties:
  dtheta_plus: 0.98643669237119957
  step_length: 0.28666666666666668
  step_duration: 0.73384844653354919
  speed: 0.39063469851409055
  max_abs_torque: 12.709705756878886
  min_normal_force_mg: 0.81074119014864576
  max_friction_ratio: 0.30923150921200132
  swing_clearance_mid: 0.15680858529300423
  cost_of_transport: 0.12892694957811537
  torque_cost: 72.11251580434751
  zero_dynamics_eigenvalue: 0.70111036894132395
  impact_friction_ratio: 0.24429080757830277
  liftoff_velocity: 0.38149673911200466
provenance:
  command: rcbf robot init --model models/compact.urdf --out robots/compact --adaptive (load 7 kg at 0.17 m) (step 0.286667 m, degree 5, started from the neighbouring load's rabbit_0.29.yaml)
  rcbf_version: 0.1.0
  git: 635a951
  date: 2026-12-22T07:45:45Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 72.1118
  max_constraint_violation: 3.6912e-06
  feasible: true
  evaluations: 590
  seconds: 0.189787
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
  constraint.periodicity: -3.6912e-06
  constraint.eigenvalue: -0.19889
  constraint.phase_velocity: -2.94507
  constraint.torque_q31: -0.995929
  constraint.torque_q32: -0.996857
  constraint.torque_q41: -0.998622
  constraint.torque_q42: -0.992821
  constraint.normal_force: -0.610737
  constraint.friction+: -0.268499
  constraint.friction-: -0.385424
  constraint.clearance: -3.48558e-07
  constraint.clearance_mid: -2.8246
  constraint.swing_descent: -3.84916
  constraint.impact_friction+: -0.820172
  constraint.impact_friction-: -0.345548
  constraint.liftoff: -0.2815
