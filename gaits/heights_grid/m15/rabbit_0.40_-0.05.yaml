format: rcbf-gait-1
model:
  file: models/rabbit.yaml
  load_mass: 15
  load_position: 0.23999999999999999
  rotor_inertia: false
  femur_length: 0.40000000000000002
  tibia_length: 0.40000000000000002
phase:
  theta_plus: -0.16366791179690854
  theta_minus: 0.35098718591819894
bezier:
  degree: 5
  coefficients:
    q31: [-0.18223103140767483, 0.045606969694632349, 0.086381901621297219, 0.047098022814108839, 0.20046435874295868, 0.21050978155732969]
    q32: [0.21050978155732969, 0.09551322265601761, -0.33418572183912681, -0.89837741355863554, -0.51329856164706633, -0.18223103140767483]
    q41: [0.14134330640136616, -0.06829359614836758, 3.2175075897046632e-18, 0, 0.096392788740205612, 0.38517187590157209]
    q42: [0.38517187590157209, 0.82104325098309827, 1.8, 1.8, 1.0016080797792084, 0.14134330640136616]
properties:
  dtheta_plus: 0.9820881620629065
  step_length: 0.40000000000000008
  step_height: -0.050000000000000003
  step_duration: 0.61149543670654938
  speed: 0.65413407196357565
  max_abs_torque: 12.815666166167848
  min_normal_force_mg: 0.20000034633344552
  max_friction_ratio: 0.500042186268706
  swing_clearance_mid: 0.2126306230034451
  cost_of_transport: 0.14522820890891083
  torque_cost: 68.072883663249755
  zero_dynamics_eigenvalue: 0.48565601403207792
  impact_friction_ratio: 0.25937598124822259
  liftoff_velocity: 0.69582980913453674
provenance:
  command: rcbf gait library --clearance-floor 0.06 --descent-rate 0.1 --speed-min 0.3 --friction 0.5 --torso-max 0.6 --reach-r1 0.5 --step-first 0.3 --step-spacing 0.05 --step-count 8 --max-seconds 60 --height-min -0.2 --height-max 0.2 --height-spacing 0.05 --out gaits/heights_grid --loads 0,5,10,15,20 (load 15 kg) (step 0.4 m, height -0.05 m, degree 5, started from rabbit_0.40.yaml)
  rcbf_version: 0.1.0
  git: 1323ce1-dirty
  date: 2026-12-22T11:14:40Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 68.0729
  max_constraint_violation: 8.37229e-06
  feasible: true
  evaluations: 816
  seconds: 0.129989
  nlopt_status: 3
  settings.step_length: 0.4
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
  constraint.periodicity: 4.01062e-07
  constraint.eigenvalue: -0.414344
  constraint.phase_velocity: -8.46131
  constraint.torque_q31: -0.998604
  constraint.torque_q32: -0.9927
  constraint.torque_q41: -0.99902
  constraint.torque_q42: -0.994006
  constraint.normal_force: -6.98954e-07
  constraint.friction+: 8.37229e-06
  constraint.friction-: -0.200009
  constraint.torso: -0.905317
  constraint.reach: -0.4
  constraint.clearance: 7.17894e-07
  constraint.corner_previous_front: -0.48636
  constraint.corner_current_front: -3.06469
  constraint.clearance_mid: -3.25261
  constraint.swing_descent: -4.14378
  constraint.impact_friction+: -0.735053
  constraint.impact_friction-: -0.232917
  constraint.liftoff: -0.420441
  constraint.speed_min: -1.18045
