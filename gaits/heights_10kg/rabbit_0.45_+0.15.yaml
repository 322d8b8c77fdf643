format: rcbf-gait-1
model:
  file: models/rabbit.yaml
  load_mass: 10
  load_position: 0.23999999999999999
  rotor_inertia: false
  femur_length: 0.40000000000000002
  tibia_length: 0.40000000000000002
phase:
  theta_plus: -0.40482391361215053
  theta_minus: 0.23778214529658834
bezier:
  degree: 5
  coefficients:
    q31: [-1.5696386252519072, -3.2662107123838382, -0.78919852657242429, -0.63148730214446569, 0.7315173817000874, -0.51842842694804969]
    q32: [-0.51842842694804969, -2.3105048860335442, 1.487853464702372, -1.1166576592361617, -1.4999815701904649, -1.5696386252519072]
    q41: [1.1524932382515503, 1.3972490060730145, 0.00011080181566193494, 0.00038795657699852297, 1.4650674960769227e-06, 0.33528495946131293]
    q42: [0.33528495946131293, 0.76715317137969752, 1.7999271941129906, 1.7481181477713985, 1.7998514283539373, 1.1524932382515503]
properties:
  dtheta_plus: 0.29608835374788434
  step_length: 0.44999999999999996
  step_height: 0.14999999999999999
  step_duration: 1.531079325693411
  speed: 0.29391031049041128
  max_abs_torque: 90.831060370235022
  min_normal_force_mg: 0.79473116698505242
  max_friction_ratio: 0.27687940436715075
  swing_clearance_mid: 0.44632170769202861
  cost_of_transport: 1.2791771793835758
  torque_cost: 12045.434446845549
  zero_dynamics_eigenvalue: 0.40819842717674087
  impact_friction_ratio: 0.37056736043159522
  liftoff_velocity: 0.08397984183841016
provenance:
  command: rcbf gait library --clearance-floor 0.06 --descent-rate 0.1 --friction 0.5 --step-first 0.3 --step-spacing 0.05 --step-count 8 --max-seconds 60 --height-min -0.2 --height-max 0.2 --height-spacing 0.05 --out /tmp/heights_m10f (step 0.45 m, height 0.15 m, degree 5, started from rabbit_0.45_+0.10.yaml)
  rcbf_version: 0.1.0
  git: 1920049-dirty
  date: 2026-12-22T08:05:31Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 12045.4
  max_constraint_violation: 7.03449e-06
  feasible: true
  evaluations: 691
  seconds: 0.212953
  nlopt_status: 3
  settings.step_length: 0.45
  settings.step_height: 0.15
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
  constraint.periodicity: -7.03449e-06
  constraint.eigenvalue: -0.491802
  constraint.phase_velocity: -1.19173
  constraint.torque_q31: -0.633305
  constraint.torque_q32: -0.95653
  constraint.torque_q41: -0.683398
  constraint.torque_q42: -0.990278
  constraint.normal_force: -0.59473
  constraint.friction+: -0.421593
  constraint.friction-: -0.295619
  constraint.clearance: -0.000437525
  constraint.corner_current_back: -4.75737
  constraint.corner_target_near: -2.29597
  constraint.clearance_mid: -7.92643
  constraint.swing_descent: -29.4463
  constraint.impact_friction+: -0.121368
  constraint.impact_friction-: -0.816321
  constraint.liftoff: -0.213183
