format: rcbf-gait-1
model:
  file: models/rabbit.yaml
  load_mass: 0
  rotor_inertia: false
  femur_length: 0.40000000000000002
  tibia_length: 0.40000000000000002
phase:
  theta_plus: -0.1670036436602966
  theta_minus: 0.49140022462001592
bezier:
  degree: 5
  coefficients:
    q31: [-0.1754871139923182, 0.045497215888220088, 0.17712555278286704, 0.21367135470667459, 0.29258289440778323, 0.32866342947554039]
    q32: [0.32866342947554039, 0.22833252759031203, -0.15837664892273795, -0.7332702505297225, -0.4609164691705408, -0.1754871139923182]
    q41: [0.1545915421873047, -0.017191531386079956, 2.4212735369713686e-18, 3.0397016816023032e-17, 0.21139166326032896, 0.46309819181221262]
    q42: [0.46309819181221262, 0.86332856021056958, 1.8, 1.8, 1.0232918631154151, 0.1545915421873047]
properties:
  dtheta_plus: 1.1313548566395009
  step_length: 0.50000000000000011
  step_height: -0.10000000000000001
  step_duration: 0.60539013074930559
  speed: 0.82591369532426695
  max_abs_torque: 15.482031798902348
  min_normal_force_mg: 0.20000002595051181
  max_friction_ratio: 0.50004755321232752
  swing_clearance_mid: 0.22763622642675149
  cost_of_transport: 0.12878738372661086
  torque_cost: 69.086984932083098
  zero_dynamics_eigenvalue: 0.36574735623451082
  impact_friction_ratio: 0.30459395969012237
  liftoff_velocity: 0.77746946655391758
provenance:
  command: rcbf gait library --clearance-floor 0.06 --descent-rate 0.1 --speed-min 0.3 --friction 0.5 --torso-max 0.6 --reach-r1 0.5 --step-first 0.3 --step-spacing 0.05 --step-count 8 --max-seconds 60 --height-min -0.2 --height-max 0.2 --height-spacing 0.05 --out gaits/heights_grid --loads 0,5,10,15,20 (load 0 kg) (step 0.5 m, height -0.1 m, degree 5, started from rabbit_0.50_-0.05.yaml)
  rcbf_version: 0.1.0
  git: 1323ce1-dirty
  date: 2026-12-22T11:15:03Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 69.087
  max_constraint_violation: 9.52544e-06
  feasible: true
  evaluations: 478
  seconds: 0.0772119
  nlopt_status: 3
  settings.step_length: 0.5
  settings.step_height: -0.1
  settings.stone_width: 0.05
  settings.corner_clearance: 0.02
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
  constraint.periodicity: 6.7891e-07
  constraint.eigenvalue: -0.534253
  constraint.phase_velocity: -15.1926
  constraint.torque_q31: -0.997489
  constraint.torque_q32: -0.994915
  constraint.torque_q41: -0.999238
  constraint.torque_q42: -0.989347
  constraint.normal_force: -2.03375e-07
  constraint.friction+: 9.52544e-06
  constraint.friction-: -0.188656
  constraint.torso: -0.883212
  constraint.reach: -0.4
  constraint.clearance: 6.62265e-07
  constraint.corner_previous_front: -0.286389
  constraint.corner_current_front: -3.25686
  constraint.clearance_mid: -3.55272
  constraint.swing_descent: -4.42642
  constraint.impact_friction+: -0.769681
  constraint.impact_friction-: -0.186927
  constraint.liftoff: -0.360823
  constraint.speed_min: -1.75304
