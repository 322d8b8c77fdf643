format: rcbf-gait-1
model:
  file: models/rabbit.yaml
  load_mass: 5
  load_position: 0.41999999999999998
  rotor_inertia: false
  femur_length: 0.40000000000000002
  tibia_length: 0.40000000000000002
phase:
  theta_plus: -0.33646596282372676
  theta_minus: 0.36981612237180861
bezier:
  degree: 5
  coefficients:
    q31: [-0.75593459156554854, -0.7724613804714614, -0.26646859945714052, 0.075459171101453434, -0.073759073791392585, 0.093848853396685139]
    q32: [0.093848853396685139, 0.034999529926934059, 0.43286940812853125, -0.76169140918290079, -1.1290448034088307, -0.75593459156554854]
    q41: [0.31413183127727007, 0.4303764903968485, 0, 0, 0, 0.027129111743873422]
    q42: [0.027129111743873422, 0.18485465105408685, 0, 1.8, 1.2393204492352807, 0.31413183127727007]
properties:
  dtheta_plus: 0.95329999957119826
  step_length: 0.55000000000000004
  step_duration: 1.0466131902677125
  speed: 0.52550455613818126
  max_abs_torque: 33.270991214084837
  min_normal_force_mg: 0.51272552628983536
  max_friction_ratio: 0.59997020525209599
  swing_clearance_mid: 0.093361155950647035
  cost_of_transport: 0.15845654706111634
  torque_cost: 538.38956844964423
  zero_dynamics_eigenvalue: 0.51838351403067306
  impact_friction_ratio: 0.4363501252707328
  liftoff_velocity: 0.44125513159581548
provenance:
  command: rcbf gait grid --clearance-floor 0.06 --descent-rate 0.1 --out gaits/grid (load 5 kg at 0.42 m) (step 0.55 m, degree 5, started from the neighbouring load's rabbit_0.55.yaml)
  rcbf_version: 0.1.0
  git: ac2c052-dirty
  date: 2026-12-17T05:56:49Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 538.386
  max_constraint_violation: 4.22392e-06
  feasible: true
  evaluations: 714
  seconds: 0.64644
  nlopt_status: 3
  settings.step_length: 0.55
  settings.speed: free
  settings.degree: 5
  settings.torque_limit: 150
  settings.min_normal_fraction: 0.2
  settings.friction: 0.6
  settings.clearance_mid: 0.05
  settings.clearance_floor: 0.06
  settings.max_eigenvalue: 0.9
  settings.samples: 26
  settings.steps: 100
  settings.final_steps: 400
  settings.final_samples: 201
  constraint.periodicity: -4.22392e-06
  constraint.eigenvalue: -0.381616
  constraint.phase_velocity: -3.37023
  constraint.torque_q31: -0.950861
  constraint.torque_q32: -0.950801
  constraint.torque_q41: -0.988379
  constraint.torque_q42: -0.995937
  constraint.normal_force: -0.312723
  constraint.friction+: -1.44335e-05
  constraint.friction-: -0.431175
  constraint.clearance: -0.0864417
  constraint.clearance_mid: -0.867223
  constraint.swing_descent: -3.37951
  constraint.impact_friction+: -0.94986
  constraint.impact_friction-: -0.149992
  constraint.liftoff: -0.267001
