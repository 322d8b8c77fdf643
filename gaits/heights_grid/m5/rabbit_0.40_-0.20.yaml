format: rcbf-gait-1
model:
  file: models/rabbit.yaml
  load_mass: 5
  load_position: 0.23999999999999999
  rotor_inertia: false
  femur_length: 0.40000000000000002
  tibia_length: 0.40000000000000002
phase:
  theta_plus: -0.095322972237181197
  theta_minus: 0.4992149889486186
bezier:
  degree: 5
  coefficients:
    q31: [-0.019184896545370783, 0.19246416730273938, 0.059036731869993579, 0.32798622392329502, 0.13564929456390135, 0.085507281278770803]
    q32: [0.085507281278770803, -0.050076461750308748, -0.64992137424284679, -0.29553966345880112, -0.26336044009899728, -0.019184896545370783]
    q41: [0.14456451699304518, -0.17915544676191042, 0, 0.34725296349066848, 0.82959009075775481, 1.1242560837163615]
    q42: [1.1242560837163615, 1.4589042218977644, 1.8, 1.8, 1.0916210683947372, 0.14456451699304518]
properties:
  dtheta_plus: 0.64262692889350093
  step_length: 0.40000000000000002
  step_height: -0.20000000000000001
  step_duration: 0.69984301999525211
  speed: 0.57155674711553706
  max_abs_torque: 29.871360235221239
  min_normal_force_mg: 0.19999621304783757
  max_friction_ratio: 0.2441042490497887
  swing_clearance_mid: 0.24268282507250905
  cost_of_transport: 0.34130476446954955
  torque_cost: 287.1717399456337
  zero_dynamics_eigenvalue: 0.21613324655431718
  impact_friction_ratio: 0.16927093597735676
  liftoff_velocity: 0.61427537925721942
provenance:
  command: rcbf gait library --clearance-floor 0.06 --descent-rate 0.1 --speed-min 0.3 --friction 0.5 --torso-max 0.6 --step-first 0.3 --step-spacing 0.05 --step-count 8 --max-seconds 60 --height-min -0.2 --height-max 0.2 --height-spacing 0.05 --out gaits/heights_grid/m5 (step 0.4 m, height -0.2 m, degree 5, started from rabbit_0.40_-0.15.yaml)
  rcbf_version: 0.1.0
  git: 5f7d850-dirty
  date: 2026-12-22T10:32:24Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 287.172
  max_constraint_violation: 4.05123e-06
  feasible: true
  evaluations: 783
  seconds: 0.19054
  nlopt_status: 3
  settings.step_length: 0.4
  settings.step_height: -0.2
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
  constraint.periodicity: -1.44327e-06
  constraint.eigenvalue: -0.683867
  constraint.phase_velocity: -5.23457
  constraint.torque_q31: -0.99417
  constraint.torque_q32: -0.993229
  constraint.torque_q41: -0.989012
  constraint.torque_q42: -0.960342
  constraint.normal_force: 4.05123e-06
  constraint.friction+: -0.0984411
  constraint.friction-: -0.0784418
  constraint.torso: -0.72649
  constraint.clearance: -1.0915e-06
  constraint.corner_previous_front: -0.117951
  constraint.corner_current_front: -3.52551
  constraint.clearance_mid: -3.85366
  constraint.swing_descent: -7.84322
  constraint.impact_friction+: -0.659884
  constraint.impact_friction-: -0.32609
  constraint.liftoff: -0.274481
  constraint.speed_min: -0.905191
