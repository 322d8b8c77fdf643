format: rcbf-gait-1
model:
  file: models/rabbit.yaml
  load_mass: 10
  load_position: 0.63
  rotor_inertia: false
  femur_length: 0.40000000000000002
  tibia_length: 0.40000000000000002
phase:
  theta_plus: -0.37222061226219444
  theta_minus: 0.4013250765426925
bezier:
  degree: 5
  coefficients:
    q31: [-0.74210217067424966, -0.84092177480497976, -0.08342597121428949, -0.06487390322659603, -0.026099224240207504, 0.17545736768637291]
    q32: [0.17545736768637291, 0.10455433714641259, 0.89096828620733892, -0.97836571884608348, -1.1478663355212422, -0.74210217067424966]
    q41: [0.30799383441927175, 0.6123357839986352, 0, 9.5172621953493186e-18, 2.7755533263981551e-16, 0.019966135307800427]
    q42: [0.019966135307800427, 0.23433125204105104, 0, 1.8, 1.2727948090152676, 0.30799383441927175]
properties:
  dtheta_plus: 0.88226755943125412
  step_length: 0.60000000000000009
  step_duration: 1.1584057494630806
  speed: 0.51795323035827401
  max_abs_torque: 51.886090381767829
  min_normal_force_mg: 0.4731696456219861
  max_friction_ratio: 0.59995354695702519
  swing_clearance_mid: 0.1096615668160078
  cost_of_transport: 0.20493279177973026
  torque_cost: 1103.2526895644964
  zero_dynamics_eigenvalue: 0.48227380451242824
  impact_friction_ratio: 0.45224774618703845
  liftoff_velocity: 0.40423493925530818
provenance:
  command: rcbf gait grid --clearance-floor 0.06 --descent-rate 0.1 --out gaits/grid (load 10 kg at 0.63 m) (step 0.6 m, degree 5, started from the neighbouring load's rabbit_0.60.yaml)
  rcbf_version: 0.1.0
  git: ac2c052-dirty
  date: 2026-12-17T05:57:00Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 1103.24
  max_constraint_violation: 6.33448e-06
  feasible: true
  evaluations: 579
  seconds: 0.295265
  nlopt_status: 3
  settings.step_length: 0.6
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
  constraint.periodicity: -6.33448e-06
  constraint.eigenvalue: -0.417726
  constraint.phase_velocity: -2.406
  constraint.torque_q31: -0.881162
  constraint.torque_q32: -0.954329
  constraint.torque_q41: -0.99198
  constraint.torque_q42: -0.995323
  constraint.normal_force: -0.273166
  constraint.friction+: -2.08391e-05
  constraint.friction-: -0.515658
  constraint.clearance: -0.114224
  constraint.clearance_mid: -1.19323
  constraint.swing_descent: -3.21366
  constraint.impact_friction+: -0.958759
  constraint.impact_friction-: -0.134625
  constraint.liftoff: -0.217302
