format: rcbf-gait-1
model:
  file: models/rabbit.yaml
  load_mass: 5
  load_position: 0.23999999999999999
  rotor_inertia: false
  femur_length: 0.40000000000000002
  tibia_length: 0.40000000000000002
phase:
  theta_plus: -0.40416820893187727
  theta_minus: 0.43943805074492787
bezier:
  degree: 5
  coefficients:
    q31: [-1.1031523224917084, -1.450583176979205, -0.38428879808168848, 0.12517427480796303, -0.24125738067311037, -0.086819805021505436]
    q32: [-0.086819805021505436, -0.32101489131632899, -0.14254298780124752, -0.24932611360533125, -1.4339803723280538, -1.1031523224917084]
    q41: [0.35504240426875799, 0.79903105158313181, 0, 0, 8.8930005045443766e-06, 0.009589888681962401]
    q42: [0.009589888681962401, 0.19181035254198017, 1.652408409639704, 0.72746661898492215, 1.3048067065009255, 0.35504240426875799]
properties:
  dtheta_plus: 0.93490748408762625
  step_length: 0.65000000000000013
  step_duration: 1.1639676917139414
  speed: 0.55843474404592419
  max_abs_torque: 62.710424628795444
  min_normal_force_mg: 0.37223473813513069
  max_friction_ratio: 0.50000000228219621
  swing_clearance_mid: 0.14743112120775914
  cost_of_transport: 0.20044328770796277
  torque_cost: 1128.1489640933246
  zero_dynamics_eigenvalue: 0.41108962204427152
  impact_friction_ratio: 0.4775495625769815
  liftoff_velocity: 0.41638225937796669
provenance:
  command: rcbf gait library --clearance-floor 0.06 --descent-rate 0.1 --speed-min 0.3 --friction 0.5 --torso-max 0.6 --reach-r1 0.5 --step-first 0.3 --step-spacing 0.05 --step-count 8 --max-seconds 60 --height-min -0.2 --height-max 0.2 --height-spacing 0.05 --out gaits/heights_grid --loads 0,5,10,15,20 (load 5 kg) (step 0.65 m, degree 5, started from rabbit_0.60.yaml)
  rcbf_version: 0.1.0
  git: 1323ce1-dirty
  date: 2026-12-22T11:14:12Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 1128.15
  max_constraint_violation: 1.3436e-06
  feasible: true
  evaluations: 4750
  seconds: 0.774717
  nlopt_status: 3
  settings.step_length: 0.65
  settings.speed: free
  settings.reach_R1: 0.5
  settings.speed_min: 0.3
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
  constraint.periodicity: -1.3436e-06
  constraint.eigenvalue: -0.48891
  constraint.phase_velocity: -3.72026
  constraint.torque_q31: -0.876429
  constraint.torque_q32: -0.825217
  constraint.torque_q41: -0.990766
  constraint.torque_q42: -0.991437
  constraint.normal_force: -0.172234
  constraint.friction+: -6.32187e-09
  constraint.friction-: -0.3181
  constraint.torso: 2.68481e-11
  constraint.reach: -0.4
  constraint.clearance: -0.125004
  constraint.clearance_mid: -1.94862
  constraint.swing_descent: -3.59063
  constraint.impact_friction+: -0.882125
  constraint.impact_friction-: -0.0202589
  constraint.liftoff: -0.229542
  constraint.speed_min: -0.861461
