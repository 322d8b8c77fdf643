format: rcbf-gait-1
model:
  file: models/rabbit.yaml
  load_mass: 10
  load_position: 0.23999999999999999
  rotor_inertia: false
  femur_length: 0.40000000000000002
  tibia_length: 0.40000000000000002
phase:
  theta_plus: -0.12109768775265273
  theta_minus: 0.26772395309198899
bezier:
  degree: 5
  coefficients:
    q31: [-0.14702105320700309, 0.049842883420744721, 0.069792115112855296, 0.045708884184167804, 0.086614829780316593, 0.035175496914534816]
    q32: [0.035175496914534816, -0.10388145021659401, -0.48901383064089848, -0.81267636082345507, -0.41032154740376892, -0.14702105320700309]
    q41: [0.13965883763634623, -0.06974434958549125, 1.7403834257648592e-19, 0, 0.23296797154436882, 0.55290901908255385]
    q42: [0.55290901908255385, 0.98440655440176839, 1.8, 1.7002378595517655, 0.83832479272028537, 0.13965883763634623]
properties:
  dtheta_plus: 0.75942691062039958
  step_length: 0.29999999999999993
  step_height: -0.050000000000000003
  step_duration: 0.56697001924299728
  speed: 0.52912850736014516
  max_abs_torque: 14.080677789264788
  min_normal_force_mg: 0.19477502617402312
  max_friction_ratio: 0.31051279932980574
  swing_clearance_mid: 0.19867740803636086
  cost_of_transport: 0.1462629649117187
  torque_cost: 62.476382954001487
  zero_dynamics_eigenvalue: 0.46997760842742253
  impact_friction_ratio: 0.19956353948397956
  liftoff_velocity: 0.69740201153074599
provenance:
  command: rcbf gait library --clearance-floor 0.06 --descent-rate 0.1 --friction 0.5 --step-first 0.3 --step-spacing 0.05 --step-count 8 --max-seconds 60 --height-min -0.2 --height-max 0.2 --height-spacing 0.05 --out /tmp/heights_m10f (step 0.3 m, height -0.05 m, degree 5, started from rabbit_0.30.yaml)
  rcbf_version: 0.1.0
  git: 1920049-dirty
  date: 2026-12-22T08:05:20Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 62.4764
  max_constraint_violation: 5.99837e-06
  feasible: true
  evaluations: 1105
  seconds: 0.236919
  nlopt_status: 3
  settings.step_length: 0.3
  settings.step_height: -0.05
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
  constraint.periodicity: 2.29867e-07
  constraint.eigenvalue: -0.430022
  constraint.phase_velocity: -5.46074
  constraint.torque_q31: -0.999233
  constraint.torque_q32: -0.991188
  constraint.torque_q41: -0.998926
  constraint.torque_q42: -0.996909
  constraint.normal_force: 5.99837e-06
  constraint.friction+: -0.0410777
  constraint.friction-: -0.156852
  constraint.clearance: -2.20679e-08
  constraint.corner_previous_front: -0.56864
  constraint.corner_current_front: -2.58232
  constraint.clearance_mid: -2.97355
  constraint.swing_descent: -6.4089
  constraint.impact_friction+: -0.686036
  constraint.impact_friction-: -0.294627
  constraint.liftoff: -0.525938
