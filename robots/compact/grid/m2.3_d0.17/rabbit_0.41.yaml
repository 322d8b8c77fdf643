format: rcbf-gait-1
model:
  file: models/compact.urdf
  load_mass: 2.3000000000000003
  load_position: 0.17000000000000001
  rotor_inertia: false
  femur_length: 0.29999999999999999
  tibia_length: 0.35999999999999999
phase:
  theta_plus: -0.31049325567040442
  theta_minus: 0.32553453206578242
bezier:
  degree: 5
  coefficients:
    q31: [-0.63599317115146348, -0.59883973800439572, -0.1431921422970433, -0.050378950274043877, -0.073739505512306999, 0.091350988081063844]
    q32: [0.091350988081063844, 0.050532430911918426, 0.60975098436545383, -0.79104509841471504, -1.0236047465545248, -0.63599317115146348]
    q41: [0.20280480218310676, 0.3176614416003582, 0, 1.1468063776170698e-16, 0.019616815563762421, 0.035448829018587598]
    q42: [0.035448829018587598, 0.25219335226303558, 2.6072468209875415e-18, 1.2792900916269141, 1.0049214951633845, 0.20280480218310676]
properties:
  dtheta_plus: 1.0733377581298802
  step_length: 0.41166666666666657
  step_duration: 0.92769034158601893
  speed: 0.44375439541912626
  max_abs_torque: 23.060043835834968
  min_normal_force_mg: 0.54627751746675624
  max_friction_ratio: 0.54386106288451386
  swing_clearance_mid: 0.050735340053776667
  cost_of_transport: 0.09560887045925584
  torque_cost: 225.36520376726543
  zero_dynamics_eigenvalue: 0.58057901309202287
  impact_friction_ratio: 0.32997864104042091
  liftoff_velocity: 0.3813645596304322
provenance:
  command: rcbf robot init --model models/compact.urdf --out robots/compact --adaptive (load 2.3 kg at 0.17 m) (step 0.411667 m, degree 5, started from the neighbouring load's rabbit_0.41.yaml)
  rcbf_version: 0.1.0
  git: 635a951
  date: 2026-12-22T07:45:41Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 225.363
  max_constraint_violation: 4.00431e-06
  feasible: true
  evaluations: 532
  seconds: 0.169301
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
  constraint.periodicity: -4.00431e-06
  constraint.eigenvalue: -0.319421
  constraint.phase_velocity: -3.04013
  constraint.torque_q31: -0.976366
  constraint.torque_q32: -0.985261
  constraint.torque_q41: -0.992078
  constraint.torque_q42: -0.99951
  constraint.normal_force: -0.346275
  constraint.friction+: -0.0306663
  constraint.friction-: -0.38928
  constraint.clearance: 1.04584e-06
  constraint.clearance_mid: -0.237447
  constraint.swing_descent: -2.14591
  constraint.impact_friction+: -0.88314
  constraint.impact_friction-: -0.256422
  constraint.liftoff: -0.222736
