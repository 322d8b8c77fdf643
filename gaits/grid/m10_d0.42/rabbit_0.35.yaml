format: rcbf-gait-1
model:
  file: models/rabbit.yaml
  load_mass: 10
  load_position: 0.41999999999999998
  rotor_inertia: false
  femur_length: 0.40000000000000002
  tibia_length: 0.40000000000000002
phase:
  theta_plus: -0.2027542560562472
  theta_minus: 0.24058341668892327
bezier:
  degree: 5
  coefficients:
    q31: [-0.36387015552667445, -0.13411805330769627, -0.017857176954590333, 0.027239115928578132, 0.072904399303478196, 0.17292491703305404]
    q32: [0.17292491703305404, 0.19358908506180972, -0.11734646617413964, -0.83926381202065492, -0.75376896261271009, -0.36387015552667445]
    q41: [0.27529355731914174, 0.036478280409548119, 2.5153200113619148e-16, 3.851352869894045e-16, 3.4518130529289013e-16, 0.088378757690025678]
    q42: [0.088378757690025678, 0.23869389804175423, 1.3605419598721078, 1.8, 1.189148292282822, 0.27529355731914174]
properties:
  dtheta_plus: 0.88822378152667092
  step_length: 0.34999999999999987
  step_duration: 0.83876226445427016
  speed: 0.41728152878661373
  max_abs_torque: 17.95851139240046
  min_normal_force_mg: 0.88070122693554076
  max_friction_ratio: 0.33066456776244513
  swing_clearance_mid: 0.16363117338476357
  cost_of_transport: 0.16620306929490428
  torque_cost: 155.15580481308402
  zero_dynamics_eigenvalue: 0.69535345750516908
  impact_friction_ratio: 0.32695281334034482
  liftoff_velocity: 0.43762830641092809
provenance:
  command: rcbf gait grid --clearance-floor 0.06 --descent-rate 0.1 --out gaits/grid (load 10 kg at 0.42 m) (step 0.35 m, degree 5, started from the neighbouring load's rabbit_0.35.yaml)
  rcbf_version: 0.1.0
  git: ac2c052-dirty
  date: 2026-12-17T05:56:51Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 155.155
  max_constraint_violation: 3.93518e-06
  feasible: true
  evaluations: 576
  seconds: 0.218508
  nlopt_status: 3
  settings.step_length: 0.35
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
  constraint.periodicity: -3.93518e-06
  constraint.eigenvalue: -0.204647
  constraint.phase_velocity: -2.05017
  constraint.torque_q31: -0.990254
  constraint.torque_q32: -0.9957
  constraint.torque_q41: -0.996997
  constraint.torque_q42: -0.985666
  constraint.normal_force: -0.680697
  constraint.friction+: -0.24893
  constraint.friction-: -0.420307
  constraint.clearance: -4.10432e-07
  constraint.clearance_mid: -2.27262
  constraint.swing_descent: -4.41036
  constraint.impact_friction+: -0.881057
  constraint.impact_friction-: -0.259528
  constraint.liftoff: -0.357763
