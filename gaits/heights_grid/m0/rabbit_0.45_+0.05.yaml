format: rcbf-gait-1
model:
  file: models/rabbit.yaml
  load_mass: 0
  rotor_inertia: false
  femur_length: 0.40000000000000002
  tibia_length: 0.40000000000000002
phase:
  theta_plus: -0.32320238749706021
  theta_minus: 0.26389273106609951
bezier:
  degree: 5
  coefficients:
    q31: [-1.026964277556303, -1.0949341927987564, -0.65658876857111625, 0.45825264864403986, -0.17520062009443449, -0.17603660932860049]
    q32: [-0.17603660932860049, -0.37098982423855309, -0.72814283426404625, -0.68791844574885941, -1.5, -1.026964277556303]
    q41: [0.62958038978221709, 0.61380096682171759, 1.7448853302450169e-15, 1.1102082015485796e-16, 6.2682555679186361e-17, 0.10191529045313137]
    q42: [0.10191529045313137, 0.29451627680557474, 1.7999999999999996, 1.7999999999999992, 1.8, 0.62958038978221709]
properties:
  dtheta_plus: 0.78363864940567185
  step_length: 0.45000000000000001
  step_height: 0.050000000000000003
  step_duration: 1.1373499037246411
  speed: 0.39565660358902849
  max_abs_torque: 38.176990414345845
  min_normal_force_mg: 0.51808125476973255
  max_friction_ratio: 0.49999988954608093
  swing_clearance_mid: 0.2151024880141712
  cost_of_transport: 0.25702060542255833
  torque_cost: 988.78755465431243
  zero_dynamics_eigenvalue: 0.4892797003884779
  impact_friction_ratio: 0.24256363757683061
  liftoff_velocity: 0.358585039389407
provenance:
  command: rcbf gait library --clearance-floor 0.06 --descent-rate 0.1 --speed-min 0.3 --friction 0.5 --torso-max 0.6 --step-first 0.3 --step-spacing 0.05 --step-count 8 --max-seconds 60 --height-min -0.2 --height-max 0.2 --height-spacing 0.05 --out gaits/heights_grid/m0 (step 0.45 m, height 0.05 m, degree 5, started from rabbit_0.45.yaml)
  rcbf_version: 0.1.0
  git: 5f7d850-dirty
  date: 2026-12-22T10:31:50Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 988.785
  max_constraint_violation: 2.84265e-06
  feasible: true
  evaluations: 495
  seconds: 0.117045
  nlopt_status: 3
  settings.step_length: 0.45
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
  constraint.periodicity: -2.84265e-06
  constraint.eigenvalue: -0.41072
  constraint.phase_velocity: -2.01145
  constraint.torque_q31: -0.935395
  constraint.torque_q32: -0.942208
  constraint.torque_q41: -0.947968
  constraint.torque_q42: -0.979065
  constraint.normal_force: -0.31808
  constraint.friction+: 4.60767e-07
  constraint.friction-: -0.311196
  constraint.torso: -0.217798
  constraint.clearance: -1.47096e-08
  constraint.corner_current_back: -4.23999
  constraint.corner_target_near: -0.0651763
  constraint.clearance_mid: -3.30205
  constraint.swing_descent: -12.0371
  constraint.impact_friction+: -0.721638
  constraint.impact_friction-: -0.250182
  constraint.liftoff: -0.318467
  constraint.speed_min: -0.31888
