format: rcbf-gait-1
model:
  file: models/compact.urdf
  load_mass: 9.3000000000000007
  load_position: 0.17000000000000001
  rotor_inertia: false
  femur_length: 0.29999999999999999
  tibia_length: 0.35999999999999999
phase:
  theta_plus: -0.24074796713017685
  theta_minus: 0.26356765688877448
bezier:
  degree: 5
  coefficients:
    q31: [-0.43827051685120205, -0.23239763441583597, 0.00056675874919990318, -0.017288397615787546, 0.029439707683465596, 0.16639510334754548]
    q32: [0.16639510334754548, 0.16743024633374495, 0.50823925008952642, -0.98006869304065736, -0.93635053697546544, -0.43827051685120205]
    q41: [0.22063944157774198, 0.051073634602700313, 5.4823733279357358e-17, 0.0020777655805261043, 7.6232465095332384e-21, 0.036738439055634384]
    q42: [0.036738439055634384, 0.20947898051879438, 0.14308941473868125, 1.8, 1.3051222296709242, 0.22063944157774198]
properties:
  dtheta_plus: 1.0084267574262862
  step_length: 0.32833333333333331
  step_duration: 0.85426841939144993
  speed: 0.38434445881450957
  max_abs_torque: 13.828792111989998
  min_normal_force_mg: 0.89514367732515254
  max_friction_ratio: 0.35250604087617005
  swing_clearance_mid: 0.07547506260001402
  cost_of_transport: 0.12016469441126676
  torque_cost: 109.68782264852794
  zero_dynamics_eigenvalue: 0.67034718873234056
  impact_friction_ratio: 0.26888729701268538
  liftoff_velocity: 0.36945496064411998
provenance:
  command: rcbf robot init --model models/compact.urdf --out robots/compact --adaptive (load 9.3 kg at 0.17 m) (step 0.328333 m, degree 5, started from the neighbouring load's rabbit_0.33.yaml)
  rcbf_version: 0.1.0
  git: 635a951
  date: 2026-12-22T07:45:46Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 109.687
  max_constraint_violation: 3.59233e-06
  feasible: true
  evaluations: 536
  seconds: 0.171698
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
  constraint.periodicity: -3.59233e-06
  constraint.eigenvalue: -0.229653
  constraint.phase_velocity: -2.13154
  constraint.torque_q31: -0.992016
  constraint.torque_q32: -0.991501
  constraint.torque_q41: -0.997087
  constraint.torque_q42: -0.996496
  constraint.normal_force: -0.695142
  constraint.friction+: -0.221541
  constraint.friction-: -0.46302
  constraint.clearance: -3.48465e-07
  constraint.clearance_mid: -0.840855
  constraint.swing_descent: -2.87008
  constraint.impact_friction+: -0.839084
  constraint.impact_friction-: -0.319755
  constraint.liftoff: -0.254199
