format: rcbf-gait-1
model:
  file: models/rabbit.yaml
  load_mass: 15
  load_position: 0.23999999999999999
  rotor_inertia: false
  femur_length: 0.40000000000000002
  tibia_length: 0.40000000000000002
phase:
  theta_plus: -0.46594415312251336
  theta_minus: 0.38900268905677071
bezier:
  degree: 5
  coefficients:
    q31: [-1.4428205746434948, -2.0573747678221617, -0.52804891962751288, -0.015444844013111789, -0.25109961575824447, -0.013881608489675124]
    q32: [-0.013881608489675124, 0.19434894305966183, 1.49999999999616, -0.86691870631879275, -1.4999999999704474, -1.4428205746434948]
    q41: [1.1994927918457099, 1.615781650068103, 1.1623519817683574e-10, 1.1485872098058688e-10, 1.0678002955263965, 0.051508543896638594]
    q42: [0.051508543896638594, -1.1543743395639379, 1.8, 1.8, 1.7999999999856295, 1.1994927918457099]
properties:
  dtheta_plus: 0.73007328165830065
  step_length: 0.59999999999999998
  step_height: 0.14999999999999999
  step_duration: 400400.98124821723
  speed: 1.4984978261780208e-06
  max_abs_torque: 150.40843178376838
  min_normal_force_mg: 0.41813149748589834
  max_friction_ratio: 0.48927184361823489
  swing_clearance_mid: 0.37196646005306272
  cost_of_transport: 0.84783203910634242
  torque_cost: 1454971954.5578153
  zero_dynamics_eigenvalue: 0.42906612909064995
  impact_friction_ratio: 0.045407092190359308
  liftoff_velocity: 0.045605045694625423
provenance:
  command: rcbf gait library --clearance-floor 0.06 --descent-rate 0.1 --speed-min 0.3 --friction 0.5 --torso-max 0.6 --step-first 0.35 --step-spacing 0.05 --step-count 7 --max-seconds 60 --height-min -0.2 --height-max 0.2 --height-spacing 0.05 --out gaits/heights_grid/m15 (step 0.6 m, height 0.15 m, degree 5, started from rabbit_0.55_+0.15.yaml)
  rcbf_version: 0.1.0
  git: 5f7d850-dirty
  date: 2026-12-22T10:33:33Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 1.42466e+09
  max_constraint_violation: 20.1133
  feasible: false
  evaluations: 789
  seconds: 0.135723
  nlopt_status: 3
  settings.step_length: 0.6
  settings.step_height: 0.15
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
  constraint.periodicity: -0.00563742
  constraint.eigenvalue: -0.470934
  constraint.phase_velocity: 20.1133
  constraint.torque_q31: -0.802178
  constraint.torque_q32: -0.80853
  constraint.torque_q41: 0.015377
  constraint.torque_q42: -0.95953
  constraint.normal_force: -0.214512
  constraint.friction+: -0.407477
  constraint.friction-: 9.97324e-06
  constraint.torso: 0.00147601
  constraint.clearance: 1.52781e-05
  constraint.corner_current_back: -4.20984
  constraint.corner_target_near: -0.304604
  constraint.clearance_mid: -6.43933
  constraint.swing_descent: -12.0006
  constraint.impact_friction+: -0.544846
  constraint.impact_friction-: -0.454125
  constraint.liftoff: -0.0517931
  constraint.speed_min: 0.999995
