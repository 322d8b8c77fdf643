format: rcbf-gait-1
model:
  file: models/compact.urdf
  load_mass: 2.3000000000000003
  load_position: 0.5
  rotor_inertia: false
  femur_length: 0.29999999999999999
  tibia_length: 0.35999999999999999
phase:
  theta_plus: -0.23931613843643881
  theta_minus: 0.26522731438094899
bezier:
  degree: 5
  coefficients:
    q31: [-0.43829908941764445, -0.24427885175775502, -0.019990292548160593, -0.016705662048009242, 0.047995308045841317, 0.17144478010342235]
    q32: [0.17144478010342235, 0.1651863458640826, 0.41416658918936206, -0.98716652295420315, -0.88779411922257423, -0.43829908941764445]
    q41: [0.23580888704529021, 0.084454468087864276, 0, 1.5220112719672632e-21, 7.2254435623722421e-17, 0.043031711659996606]
    q42: [0.043031711659996606, 0.22561932744890317, 0.24240924412507664, 1.8, 1.2307676849309137, 0.23580888704529021]
properties:
  dtheta_plus: 1.0283829514249778
  step_length: 0.32833333333333325
  step_duration: 0.80393972451371576
  speed: 0.40840541065679314
  max_abs_torque: 12.46557005472887
  min_normal_force_mg: 0.74676059722311838
  max_friction_ratio: 0.36614905878754905
  swing_clearance_mid: 0.077345380055324542
  cost_of_transport: 0.107256406503639
  torque_cost: 92.977643977733592
  zero_dynamics_eigenvalue: 0.65928782619589532
  impact_friction_ratio: 0.27736671276447189
  liftoff_velocity: 0.37620227388723543
provenance:
  command: rcbf robot init --model models/compact.urdf --out robots/compact --adaptive (load 2.3 kg at 0.5 m) (step 0.328333 m, degree 5, started from the neighbouring load's rabbit_0.33.yaml)
  rcbf_version: 0.1.0
  git: 635a951
  date: 2026-12-22T07:45:52Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 92.9766
  max_constraint_violation: 4.40099e-06
  feasible: true
  evaluations: 569
  seconds: 0.180316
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
  constraint.periodicity: -4.40099e-06
  constraint.eigenvalue: -0.240712
  constraint.phase_velocity: -2.82087
  constraint.torque_q31: -0.993094
  constraint.torque_q32: -0.993349
  constraint.torque_q41: -0.997332
  constraint.torque_q42: -0.997564
  constraint.normal_force: -0.546759
  constraint.friction+: -0.174629
  constraint.friction-: -0.399373
  constraint.clearance: -4.01692e-07
  constraint.clearance_mid: -0.886473
  constraint.swing_descent: -3.0156
  constraint.impact_friction+: -0.845448
  constraint.impact_friction-: -0.310896
  constraint.liftoff: -0.252183
