format: rcbf-gait-1
model:
  file: models/rabbit.yaml
  load_mass: 15
  load_position: 0.23999999999999999
  rotor_inertia: false
  femur_length: 0.40000000000000002
  tibia_length: 0.40000000000000002
phase:
  theta_plus: -0.25814832494954043
  theta_minus: 0.44800278652989811
bezier:
  degree: 5
  coefficients:
    q31: [-0.33967254395047736, -0.1160469633309984, 0.015239891327434731, 0.070251232148570417, 0.21898154040187809, 0.42729112942301817]
    q32: [0.42729112942301817, 0.44682084679739043, -0.054464168066059145, -0.88329101302396118, -0.7787350680930365, -0.33967254395047736]
    q41: [0.1641279407027128, 0.0016644506451876373, 2.5289968585290052e-17, 0, 1.0530737116739089e-17, 0.042502816914598784]
    q42: [0.042502816914598784, 0.22646547893404489, 1.7752564407485898, 1.7999999999999996, 1.2307257456487719, 0.1641279407027128]
properties:
  dtheta_plus: 1.1466626113279976
  step_length: 0.54999999999999993
  step_height: -0.050000000000000003
  step_duration: 0.82941030129954985
  speed: 0.66312173738165558
  max_abs_torque: 22.13600796478422
  min_normal_force_mg: 0.70277376176496997
  max_friction_ratio: 0.50001055085240254
  swing_clearance_mid: 0.21660868365964409
  cost_of_transport: 0.15171148197934081
  torque_cost: 124.03202244791468
  zero_dynamics_eigenvalue: 0.49288691302816012
  impact_friction_ratio: 0.37071459566500609
  liftoff_velocity: 0.59705403434057214
provenance:
  command: rcbf gait library --clearance-floor 0.06 --descent-rate 0.1 --speed-min 0.3 --friction 0.5 --torso-max 0.6 --reach-r1 0.5 --step-first 0.3 --step-spacing 0.05 --step-count 8 --max-seconds 60 --height-min -0.2 --height-max 0.2 --height-spacing 0.05 --out gaits/heights_grid --loads 0,5,10,15,20 (load 15 kg) (step 0.55 m, height -0.05 m, degree 5, started from rabbit_0.55.yaml)
  rcbf_version: 0.1.0
  git: 1323ce1-dirty
  date: 2026-12-22T11:14:46Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 124.032
  max_constraint_violation: 7.37717e-06
  feasible: true
  evaluations: 716
  seconds: 0.114323
  nlopt_status: 3
  settings.step_length: 0.55
  settings.step_height: -0.05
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
  constraint.periodicity: 6.26621e-07
  constraint.eigenvalue: -0.407113
  constraint.phase_velocity: -7.04247
  constraint.torque_q31: -0.993439
  constraint.torque_q32: -0.995871
  constraint.torque_q41: -0.99906
  constraint.torque_q42: -0.978222
  constraint.normal_force: -0.502774
  constraint.friction+: 7.37717e-06
  constraint.friction-: -0.346386
  constraint.torso: -0.896752
  constraint.reach: -0.4
  constraint.clearance: 1.16776e-06
  constraint.corner_previous_front: -0.820453
  constraint.corner_current_front: -3.13556
  constraint.clearance_mid: -3.33217
  constraint.swing_descent: -2.25061
  constraint.impact_friction+: -0.81642
  constraint.impact_friction-: -0.121224
  constraint.liftoff: -0.303126
  constraint.speed_min: -1.2104
