format: rcbf-gait-1
model:
  file: models/rabbit.yaml
  load_mass: 5
  load_position: 0.23999999999999999
  rotor_inertia: false
  femur_length: 0.40000000000000002
  tibia_length: 0.40000000000000002
phase:
  theta_plus: -0.38560873530588752
  theta_minus: 0.33612420483189548
bezier:
  degree: 5
  coefficients:
    q31: [-1.1118826333801315, -1.4363706208341891, -0.68827002772491275, 0.60985026632022199, -0.096858843906724779, -0.098456715618525148]
    q32: [-0.098456715618525148, -0.38019085204053865, -0.53513594095526018, -0.60220084173158195, -1.5, -1.1118826333801315]
    q41: [0.62770165242245057, 0.88210965639609806, 1.471371357648543e-16, 6.6506820986755834e-16, 2.0561676202774659e-16, 0.044315697174803888]
    q42: [0.044315697174803888, 0.19338477348836169, 1.8, 1.8, 1.7422183802801174, 0.62770165242245057]
properties:
  dtheta_plus: 0.78915450706548385
  step_length: 0.55000000000000004
  step_height: 0.050000000000000003
  step_duration: 1.2666084167766249
  speed: 0.43423049516731288
  max_abs_torque: 52.751717440569941
  min_normal_force_mg: 0.66048143789690394
  max_friction_ratio: 0.49999994718100021
  swing_clearance_mid: 0.21448207296967237
  cost_of_transport: 0.28026872763444588
  torque_cost: 1659.9912297700473
  zero_dynamics_eigenvalue: 0.45943511346667432
  impact_friction_ratio: 0.30845401591322741
  liftoff_velocity: 0.26740753342861739
provenance:
  command: rcbf gait library --clearance-floor 0.06 --descent-rate 0.1 --speed-min 0.3 --friction 0.5 --torso-max 0.6 --reach-r1 0.5 --step-first 0.3 --step-spacing 0.05 --step-count 8 --max-seconds 60 --height-min -0.2 --height-max 0.2 --height-spacing 0.05 --out gaits/heights_grid --loads 0,5,10,15,20 (load 5 kg) (step 0.55 m, height 0.05 m, degree 5, started from rabbit_0.55.yaml)
  rcbf_version: 0.1.0
  git: 1323ce1-dirty
  date: 2026-12-22T11:14:23Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 1659.99
  max_constraint_violation: 2.8331e-06
  feasible: true
  evaluations: 699
  seconds: 0.110693
  nlopt_status: 3
  settings.step_length: 0.55
  settings.step_height: 0.05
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
  constraint.periodicity: -2.8331e-06
  constraint.eigenvalue: -0.440565
  constraint.phase_velocity: -2.28506
  constraint.torque_q31: -0.876553
  constraint.torque_q32: -0.980511
  constraint.torque_q41: -0.938005
  constraint.torque_q42: -0.988348
  constraint.normal_force: -0.460481
  constraint.friction+: 3.32029e-07
  constraint.friction-: -0.31417
  constraint.torso: -0.0881197
  constraint.reach: -0.4
  constraint.clearance: -5.68112e-10
  constraint.corner_current_back: -4.13217
  constraint.corner_target_near: -2.91377e-09
  constraint.clearance_mid: -3.28964
  constraint.swing_descent: -9.59905
  constraint.impact_friction+: -0.772538
  constraint.impact_friction-: -0.183036
  constraint.liftoff: -0.214532
  constraint.speed_min: -0.447469
