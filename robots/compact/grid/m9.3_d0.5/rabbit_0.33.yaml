format: rcbf-gait-1
model:
  file: models/compact.urdf
  load_mass: 9.3000000000000007
  load_position: 0.5
  rotor_inertia: false
  femur_length: 0.29999999999999999
  tibia_length: 0.35999999999999999
phase:
  theta_plus: -0.24087371881174868
  theta_minus: 0.26343576303973287
bezier:
  degree: 5
  coefficients:
    q31: [-0.4114026756073047, -0.20919317957099814, 0.027595698315569704, -0.040394286427239093, 0.054717305627874073, 0.1916417545777957]
    q32: [0.1916417545777957, 0.18423161924006901, 0.63117247744575067, -1.0546781181484732, -0.89243138533344468, -0.4114026756073047]
    q41: [0.21978728752987453, 0.068323854235096598, 1.5209939882987749e-19, 1.3694539910968597e-20, 3.098474897109104e-17, 0.038846283156380286]
    q42: [0.038846283156380286, 0.23939626124328567, 4.3262703233225675e-19, 1.8, 1.2318064819909269, 0.21978728752987453]
properties:
  dtheta_plus: 0.99774553316260517
  step_length: 0.32833333333333325
  step_duration: 0.9149668665136792
  speed: 0.35884723846273237
  max_abs_torque: 16.770096962180109
  min_normal_force_mg: 0.84973464377580255
  max_friction_ratio: 0.351573345947439
  swing_clearance_mid: 0.066951153253893392
  cost_of_transport: 0.12546310831235055
  torque_cost: 129.26951097827666
  zero_dynamics_eigenvalue: 0.66621874047386709
  impact_friction_ratio: 0.26369095534301784
  liftoff_velocity: 0.36220121781897813
provenance:
  command: rcbf robot init --model models/compact.urdf --out robots/compact --adaptive (load 9.3 kg at 0.5 m) (step 0.328333 m, degree 5, started from the neighbouring load's rabbit_0.33.yaml)
  rcbf_version: 0.1.0
  git: 635a951
  date: 2026-12-22T07:45:56Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 129.268
  max_constraint_violation: 5.9808e-06
  feasible: true
  evaluations: 518
  seconds: 0.167692
  nlopt_status: 3
  settings.step_length: 0.328333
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
  constraint.periodicity: -5.9808e-06
  constraint.eigenvalue: -0.233781
  constraint.phase_velocity: -1.34894
  constraint.torque_q31: -0.992515
  constraint.torque_q32: -0.9875
  constraint.torque_q41: -0.997438
  constraint.torque_q42: -0.996727
  constraint.normal_force: -0.650288
  constraint.friction+: -0.211233
  constraint.friction-: -0.49772
  constraint.clearance: -3.99315e-07
  constraint.clearance_mid: -0.632955
  constraint.swing_descent: -2.95224
  constraint.impact_friction+: -0.835144
  constraint.impact_friction-: -0.325193
  constraint.liftoff: -0.234588
