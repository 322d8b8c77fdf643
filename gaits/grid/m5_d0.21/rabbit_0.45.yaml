format: rcbf-gait-1
model:
  file: models/rabbit.yaml
  load_mass: 5
  load_position: 0.20999999999999999
  rotor_inertia: false
  femur_length: 0.40000000000000002
  tibia_length: 0.40000000000000002
phase:
  theta_plus: -0.26936937188905241
  theta_minus: 0.30384017044053108
bezier:
  degree: 5
  coefficients:
    q31: [-0.57498728864537607, -0.44546964185117094, -0.22258144350643419, 0.10614734009290891, -0.013843961063223983, 0.12135279309623606]
    q32: [0.12135279309623606, 0.13060032162852506, 0.24705926098480055, -0.71335480804127405, -0.93463820480723259, -0.57498728864537607]
    q41: [0.28758176589542972, 0.20038866926219123, 7.9708491039118356e-17, 2.3766732306249721e-20, 4.8281248678498987e-17, 0.041320687071372417]
    q42: [0.041320687071372417, 0.15685003525827101, 0.098776859565058522, 1.8, 1.1780804191321617, 0.28758176589542972]
properties:
  dtheta_plus: 0.96152436733713287
  step_length: 0.45000000000000001
  step_duration: 0.92665130066421486
  speed: 0.48561956334323847
  max_abs_torque: 24.223446323090396
  min_normal_force_mg: 0.71876149959961777
  max_friction_ratio: 0.44141174193506533
  swing_clearance_mid: 0.085731084429106652
  cost_of_transport: 0.13769825092553309
  torque_cost: 243.71263823405758
  zero_dynamics_eigenvalue: 0.61752705939889341
  impact_friction_ratio: 0.39784860441878378
  liftoff_velocity: 0.44278102610035619
provenance:
  command: rcbf gait grid --clearance-floor 0.06 --descent-rate 0.1 --out gaits/grid (load 5 kg at 0.21 m) (step 0.45 m, degree 5, started from the neighbouring load's rabbit_0.45.yaml)
  rcbf_version: 0.1.0
  git: ac2c052-dirty
  date: 2026-12-17T05:56:39Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 243.711
  max_constraint_violation: 3.03879e-06
  feasible: true
  evaluations: 583
  seconds: 0.279435
  nlopt_status: 3
  settings.step_length: 0.45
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
  constraint.periodicity: -3.03879e-06
  constraint.eigenvalue: -0.282473
  constraint.phase_velocity: -3.13667
  constraint.torque_q31: -0.973921
  constraint.torque_q32: -0.977433
  constraint.torque_q41: -0.992654
  constraint.torque_q42: -0.995199
  constraint.normal_force: -0.51876
  constraint.friction+: -0.113986
  constraint.friction-: -0.405908
  constraint.clearance: -0.0249071
  constraint.clearance_mid: -0.714622
  constraint.swing_descent: -3.38242
  constraint.impact_friction+: -0.927165
  constraint.impact_friction-: -0.187832
  constraint.liftoff: -0.319905
