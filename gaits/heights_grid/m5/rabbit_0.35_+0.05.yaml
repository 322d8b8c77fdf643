format: rcbf-gait-1
model:
  file: models/rabbit.yaml
  load_mass: 5
  load_position: 0.23999999999999999
  rotor_inertia: false
  femur_length: 0.40000000000000002
  tibia_length: 0.40000000000000002
phase:
  theta_plus: -0.27420544302243227
  theta_minus: 0.18138228752728591
bezier:
  degree: 5
  coefficients:
    q31: [-0.89503925844112009, -0.83659315689125202, -0.44634805760521706, 0.19863600240393017, -0.22108946075744906, -0.22291952570781975]
    q32: [-0.22291952570781975, -0.40047537163137759, -0.64690470742553863, -1.2040511607607505, -1.4999970034632093, -0.89503925844112009]
    q41: [0.61953509865325895, 0.47953138769410442, 0, 7.9840871605735553e-17, 1.2065054089961587e-16, 0.18647109428609471]
    q42: [0.18647109428609471, 0.47495015411652103, 1.8, 1.7999999999999907, 1.8, 0.61953509865325895]
properties:
  dtheta_plus: 0.66410808593387627
  step_length: 0.34999999999999992
  step_height: 0.050000000000000003
  step_duration: 1.0411462865374597
  speed: 0.33616793771026643
  max_abs_torque: 42.378223926184518
  min_normal_force_mg: 0.52714472158294068
  max_friction_ratio: 0.5000159139263094
  swing_clearance_mid: 0.21449225559180995
  cost_of_transport: 0.38532767973104781
  torque_cost: 1380.386919872856
  zero_dynamics_eigenvalue: 0.53655848349422364
  impact_friction_ratio: 0.11459530739443952
  liftoff_velocity: 0.4064406536714954
provenance:
  command: rcbf gait library --clearance-floor 0.06 --descent-rate 0.1 --speed-min 0.3 --friction 0.5 --torso-max 0.6 --step-first 0.3 --step-spacing 0.05 --step-count 8 --max-seconds 60 --height-min -0.2 --height-max 0.2 --height-spacing 0.05 --out gaits/heights_grid/m5 (step 0.35 m, height 0.05 m, degree 5, started from rabbit_0.35.yaml)
  rcbf_version: 0.1.0
  git: 5f7d850-dirty
  date: 2026-12-22T10:32:18Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 1380.39
  max_constraint_violation: 8.07827e-06
  feasible: true
  evaluations: 1804
  seconds: 0.431594
  nlopt_status: 3
  settings.step_length: 0.35
  settings.step_height: 0.05
  settings.stone_width: 0.05
  settings.corner_clearance: 0.02
  settings.speed: free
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
  constraint.periodicity: 8.69556e-07
  constraint.eigenvalue: -0.363442
  constraint.phase_velocity: -1.32759
  constraint.torque_q31: -0.927221
  constraint.torque_q32: -0.920182
  constraint.torque_q41: -0.939329
  constraint.torque_q42: -0.954172
  constraint.normal_force: -0.327145
  constraint.friction+: 8.07827e-06
  constraint.friction-: -0.396608
  constraint.torso: -0.424286
  constraint.clearance: 7.70407e-07
  constraint.corner_current_back: -4.05302
  constraint.corner_target_near: -0.522852
  constraint.clearance_mid: -3.28985
  constraint.swing_descent: -16.7204
  constraint.impact_friction+: -0.610599
  constraint.impact_friction-: -0.382899
  constraint.liftoff: -0.417597
  constraint.speed_min: -0.120555
