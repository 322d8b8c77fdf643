format: rcbf-gait-1
model:
  file: models/rabbit.yaml
  load_mass: 10
  load_position: 0.23999999999999999
  rotor_inertia: false
  femur_length: 0.40000000000000002
  tibia_length: 0.40000000000000002
phase:
  theta_plus: -0.35986611918789907
  theta_minus: 0.29272650427604824
bezier:
  degree: 5
  coefficients:
    q31: [-1.0167529920377629, -1.2054865632278173, -0.51501025414646506, 0.43900274515255616, -0.13518228398871621, -0.095606124322769548]
    q32: [-0.095606124322769548, -0.31023685904890874, -0.28757321501963146, -0.72102730231969336, -1.5, -1.0167529920377629]
    q41: [0.59719399280848828, 0.73672265208092846, 4.6926395319173057e-16, 1.1178786400111903e-16, 7.6487993446513934e-17, 0.060085504306396274]
    q42: [0.060085504306396274, 0.22296739231484075, 1.8, 1.8, 1.7999999999999989, 0.59719399280848828]
properties:
  dtheta_plus: 0.7590939964166511
  step_length: 0.49999999999999994
  step_height: 0.050000000000000003
  step_duration: 1.2703538669794181
  speed: 0.39359111897606464
  max_abs_torque: 54.67687383055425
  min_normal_force_mg: 0.81386571398402263
  max_friction_ratio: 0.42615440959018763
  swing_clearance_mid: 0.22274014350770774
  cost_of_transport: 0.30124286248186632
  torque_cost: 1845.9474556723851
  zero_dynamics_eigenvalue: 0.51399434591389481
  impact_friction_ratio: 0.29049939628213839
  liftoff_velocity: 0.28198725773253974
provenance:
  command: rcbf gait library --clearance-floor 0.06 --descent-rate 0.1 --friction 0.5 --step-first 0.3 --step-spacing 0.05 --step-count 8 --max-seconds 60 --height-min -0.2 --height-max 0.2 --height-spacing 0.05 --out /tmp/heights_m10f (step 0.5 m, height 0.05 m, degree 5, started from rabbit_0.50.yaml)
  rcbf_version: 0.1.0
  git: 1920049-dirty
  date: 2026-12-22T08:05:33Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 1845.93
  max_constraint_violation: 9.03912e-06
  feasible: true
  evaluations: 717
  seconds: 0.225149
  nlopt_status: 3
  settings.step_length: 0.5
  settings.step_height: 0.05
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
  constraint.periodicity: -9.03912e-06
  constraint.eigenvalue: -0.386006
  constraint.phase_velocity: -1.27132
  constraint.torque_q31: -0.867243
  constraint.torque_q32: -0.967122
  constraint.torque_q41: -0.917335
  constraint.torque_q42: -0.981914
  constraint.normal_force: -0.613863
  constraint.friction+: -0.0600989
  constraint.friction-: -0.367791
  constraint.clearance: -9.71405e-07
  constraint.corner_current_back: -4.29137
  constraint.corner_target_near: -3.65566e-07
  constraint.clearance_mid: -3.4548
  constraint.swing_descent: -10.3288
  constraint.impact_friction+: -0.759117
  constraint.impact_friction-: -0.201184
  constraint.liftoff: -0.238809
