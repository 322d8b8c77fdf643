format: rcbf-gait-1
model:
  file: models/rabbit.yaml
  load_mass: 0
  rotor_inertia: false
  femur_length: 0.40000000000000002
  tibia_length: 0.40000000000000002
phase:
  theta_plus: -0.16700364431107828
  theta_minus: 0.49140022412666168
bezier:
  degree: 5
  coefficients:
    q31: [-0.17548712283409745, 0.045497200644964153, 0.17712555504752309, 0.2136713532289638, 0.2925828838184415, 0.32866341957419415]
    q32: [0.32866341957419415, 0.22833251683784514, -0.1583766396752096, -0.73327024360904447, -0.46091647657640916, -0.17548712283409745]
    q41: [0.15459154358524976, -0.017191523063191522, 5.0394648713368227e-18, 0, 0.21139166928915201, 0.46309819564414645]
    q42: [0.46309819564414645, 0.86332856007626058, 1.8, 1.8, 1.0232918660609551, 0.15459154358524976]
properties:
  dtheta_plus: 1.131354856214587
  step_length: 0.5
  step_height: -0.10000000000000001
  step_duration: 0.60539012642511525
  speed: 0.8259137012236164
  max_abs_torque: 15.482031794067709
  min_normal_force_mg: 0.20000002594849278
  max_friction_ratio: 0.5000475532241685
  swing_clearance_mid: 0.22763622760378466
  cost_of_transport: 0.12878738362804279
  torque_cost: 69.086984934209056
  zero_dynamics_eigenvalue: 0.3657473575746632
  impact_friction_ratio: 0.30459396144951856
  liftoff_velocity: 0.77746946486076385
provenance:
  command: rcbf gait library --clearance-floor 0.06 --descent-rate 0.1 --speed-min 0.3 --friction 0.5 --torso-max 0.6 --step-first 0.3 --step-spacing 0.05 --step-count 8 --max-seconds 60 --height-min -0.2 --height-max 0.2 --height-spacing 0.05 --out gaits/heights_grid/m0 (step 0.5 m, height -0.1 m, degree 5, started from rabbit_0.50_-0.05.yaml)
  rcbf_version: 0.1.0
  git: 5f7d850-dirty
  date: 2026-12-22T10:31:56Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 69.087
  max_constraint_violation: 9.52544e-06
  feasible: true
  evaluations: 478
  seconds: 0.115413
  nlopt_status: 3
  settings.step_length: 0.5
  settings.step_height: -0.1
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
  constraint.periodicity: 6.78908e-07
  constraint.eigenvalue: -0.534253
  constraint.phase_velocity: -15.1926
  constraint.torque_q31: -0.997489
  constraint.torque_q32: -0.994915
  constraint.torque_q41: -0.999238
  constraint.torque_q42: -0.989347
  constraint.normal_force: -2.03372e-07
  constraint.friction+: 9.52544e-06
  constraint.friction-: -0.188656
  constraint.torso: -0.883212
  constraint.clearance: 6.62265e-07
  constraint.corner_previous_front: -0.286389
  constraint.corner_current_front: -3.25686
  constraint.clearance_mid: -3.55272
  constraint.swing_descent: -4.42642
  constraint.impact_friction+: -0.769681
  constraint.impact_friction-: -0.186927
  constraint.liftoff: -0.360823
  constraint.speed_min: -1.75304
