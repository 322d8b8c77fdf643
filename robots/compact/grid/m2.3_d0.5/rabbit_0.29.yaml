format: rcbf-gait-1
model:
  file: models/compact.urdf
  load_mass: 2.3000000000000003
  load_position: 0.5
  rotor_inertia: false
  femur_length: 0.29999999999999999
  tibia_length: 0.35999999999999999
phase:
  theta_plus: -0.20388634964611188
  theta_minus: 0.23575606678107414
bezier:
  degree: 5
  coefficients:
    q31: [-0.36489515446777748, -0.13107151118965871, 0.0092376951953240614, 0.0073422890662592387, 0.080382232291906219, 0.17209567477960824]
    q32: [0.17209567477960824, 0.15956310802289958, -0.11262964722662483, -0.96304902469894005, -0.82554659643463957, -0.36489515446777748]
    q41: [0.24977313953705091, 0.015247318606596699, 2.1312704205633807e-19, 0.00081249046718687178, 2.848747932237473e-16, 0.071406523424182244]
    q42: [0.071406523424182244, 0.25854226801685365, 1.4790385661797774, 1.8, 1.2985541110299326, 0.24977313953705091]
properties:
  dtheta_plus: 0.99786553665743649
  step_length: 0.28666666666666668
  step_duration: 0.71285428064846124
  speed: 0.40213922318863676
  max_abs_torque: 11.376491727751858
  min_normal_force_mg: 0.73977636150759984
  max_friction_ratio: 0.32134397213833615
  swing_clearance_mid: 0.14931330176106541
  cost_of_transport: 0.1200627654210883
  torque_cost: 66.204866268170946
  zero_dynamics_eigenvalue: 0.69117878513386555
  impact_friction_ratio: 0.24996338263018855
  liftoff_velocity: 0.38813165123982651
provenance:
  command: rcbf robot init --model models/compact.urdf --out robots/compact --adaptive (load 2.3 kg at 0.5 m) (step 0.286667 m, degree 5, started from the neighbouring load's rabbit_0.29.yaml)
  rcbf_version: 0.1.0
  git: 635a951
  date: 2026-12-22T07:45:52Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 66.2041
  max_constraint_violation: 4.66836e-06
  feasible: true
  evaluations: 591
  seconds: 0.194035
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
  constraint.periodicity: -4.66836e-06
  constraint.eigenvalue: -0.208821
  constraint.phase_velocity: -3.25518
  constraint.torque_q31: -0.996162
  constraint.torque_q32: -0.997327
  constraint.torque_q41: -0.998546
  constraint.torque_q42: -0.994248
  constraint.normal_force: -0.539773
  constraint.friction+: -0.224156
  constraint.friction-: -0.355244
  constraint.clearance: -3.74878e-07
  constraint.clearance_mid: -2.64179
  constraint.swing_descent: -3.94922
  constraint.impact_friction+: -0.824593
  constraint.impact_friction-: -0.339588
  constraint.liftoff: -0.279435
