format: rcbf-gait-1
model:
  file: models/rabbit.yaml
  load_mass: 10
  load_position: 0.23999999999999999
  rotor_inertia: false
  femur_length: 0.40000000000000002
  tibia_length: 0.40000000000000002
phase:
  theta_plus: -0.19285808506593674
  theta_minus: 0.52639886180494544
bezier:
  degree: 5
  coefficients:
    q31: [-0.20889423506272359, 0.025449357074600776, 0.12341675811746657, 0.14463954119852318, 0.33630854025341239, 0.42368082784740896]
    q32: [0.42368082784740896, 0.30538034795250235, -0.16742351527709656, -0.83926890545299671, -0.57673991600461039, -0.20889423506272359]
    q41: [0.13921301011770867, -0.040954541712006381, 1.4118239285716271e-17, 1.8564950500564534e-17, 0.084632945116548106, 0.31257677803920786]
    q42: [0.31257677803920786, 0.75969559321561708, 1.7999999999999994, 1.8, 1.1620644299001468, 0.13921301011770867]
properties:
  dtheta_plus: 1.1945706568180536
  step_length: 0.54999999999999982
  step_height: -0.10000000000000001
  step_duration: 0.63342571929783265
  speed: 0.86829439229226091
  max_abs_torque: 22.941473040345279
  min_normal_force_mg: 0.20000036868980173
  max_friction_ratio: 0.50004673770999619
  swing_clearance_mid: 0.22988173740001958
  cost_of_transport: 0.15082328972974013
  torque_cost: 85.483154833799389
  zero_dynamics_eigenvalue: 0.38391041006461579
  impact_friction_ratio: 0.30282783651269368
  liftoff_velocity: 0.76915320606573079
provenance:
  command: rcbf gait library --clearance-floor 0.06 --descent-rate 0.1 --friction 0.5 --step-first 0.3 --step-spacing 0.05 --step-count 8 --max-seconds 60 --height-min -0.2 --height-max 0.2 --height-spacing 0.05 --out /tmp/heights_m10f (step 0.55 m, height -0.1 m, degree 5, started from rabbit_0.55_-0.05.yaml)
  rcbf_version: 0.1.0
  git: 1920049-dirty
  date: 2026-12-22T08:05:39Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 85.4832
  max_constraint_violation: 9.36613e-06
  feasible: true
  evaluations: 664
  seconds: 0.173694
  nlopt_status: 3
  settings.step_length: 0.55
  settings.step_height: -0.1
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
  constraint.periodicity: 6.86435e-07
  constraint.eigenvalue: -0.51609
  constraint.phase_velocity: -16.0579
  constraint.torque_q31: -0.997028
  constraint.torque_q32: -0.996632
  constraint.torque_q41: -0.999279
  constraint.torque_q42: -0.976608
  constraint.normal_force: -6.60816e-07
  constraint.friction+: 9.36613e-06
  constraint.friction-: -0.20001
  constraint.clearance: 8.39845e-07
  constraint.corner_previous_front: -0.273531
  constraint.corner_current_front: -3.43495
  constraint.clearance_mid: -3.59763
  constraint.swing_descent: -3.62683
  constraint.impact_friction+: -0.768369
  constraint.impact_friction-: -0.188709
  constraint.liftoff: -0.33698
