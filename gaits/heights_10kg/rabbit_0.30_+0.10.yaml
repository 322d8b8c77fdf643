format: rcbf-gait-1
model:
  file: models/rabbit.yaml
  load_mass: 10
  load_position: 0.23999999999999999
  rotor_inertia: false
  femur_length: 0.40000000000000002
  tibia_length: 0.40000000000000002
phase:
  theta_plus: -0.25501123996588526
  theta_minus: 0.15696184964008222
bezier:
  degree: 5
  coefficients:
    q31: [-0.99886659411395717, -1.6144939597742347, -0.883939417591043, 0.14117430555278268, 0.2761945626054117, -0.25756310670972599]
    q32: [-0.25756310670972599, -1.0574719752202235, 1.1543536199075328, -1.499999562023365, -1.4999984126815142, -0.99886659411395717]
    q41: [1.0057118348591425, 1.0949631573839709, 1.3615807945762166e-07, 0.14623473276863877, 5.8746431482087416e-07, 0.34705103926261516]
    q42: [0.34705103926261516, 0.78756377190460602, 1.7999972825850405, 1.1729117193137621, 1.7999988278441614, 1.0057118348591425]
properties:
  dtheta_plus: 0.2651482555866822
  step_length: 0.29999999999999999
  step_height: 0.10000000000000001
  step_duration: 1.469970034172059
  speed: 0.20408579292500406
  max_abs_torque: 92.336099146544186
  min_normal_force_mg: 1.0307182405382957
  max_friction_ratio: 0.26069974564048504
  swing_clearance_mid: 0.23386162318162887
  cost_of_transport: 0.95812667955462427
  torque_cost: 10287.014351824675
  zero_dynamics_eigenvalue: 0.58530744761784725
  impact_friction_ratio: 0.40852931295867156
  liftoff_velocity: 0.11923741171188451
provenance:
  command: rcbf gait library --clearance-floor 0.06 --descent-rate 0.1 --friction 0.5 --torso-max 0.6 --step-first 0.3 --step-spacing 0.05 --step-count 8 --max-seconds 60 --height-min -0.2 --height-max 0.2 --height-spacing 0.05 --out /tmp/heights_t6 (step 0.3 m, height 0.1 m, degree 5, started from rabbit_0.30_+0.05.yaml)
  rcbf_version: 0.1.0
  git: e2a947f-dirty
  date: 2026-12-22T08:27:35Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 10287
  max_constraint_violation: 2.1492e-06
  feasible: true
  evaluations: 8306
  seconds: 1.91016
  nlopt_status: 3
  settings.step_length: 0.3
  settings.step_height: 0.1
  settings.stone_width: 0.05
  settings.corner_clearance: 0.02
  settings.speed: free
  settings.degree: 5
  settings.torque_limit: 150
  settings.min_normal_fraction: 0.2
  settings.friction: 0.5
  settings.clearance_mid: 0.05
  settings.clearance_floor: 0.06
  settings.max_eigenvalue: 0.9
  settings.samples: 26
  settings.steps: 100
  settings.final_steps: 400
  settings.final_samples: 201
  constraint.periodicity: -2.1492e-06
  constraint.eigenvalue: -0.314693
  constraint.phase_velocity: -0.552613
  constraint.torque_q31: -0.918592
  constraint.torque_q32: -0.909827
  constraint.torque_q41: -0.621067
  constraint.torque_q42: -0.98616
  constraint.normal_force: -0.830718
  constraint.friction+: -0.478831
  constraint.friction-: -0.3589
  constraint.torso: -0.000367166
  constraint.clearance: -2.32272e-07
  constraint.corner_current_back: -3.4859
  constraint.corner_target_near: -2.43377
  constraint.clearance_mid: -3.67723
  constraint.swing_descent: -32.8179
  constraint.impact_friction+: -0.0846771
  constraint.impact_friction-: -0.841052
  constraint.liftoff: -0.336265
