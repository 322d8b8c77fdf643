format: rcbf-gait-1
model:
  file: models/rabbit.yaml
  load_mass: 20
  load_position: 0.23999999999999999
  rotor_inertia: false
  femur_length: 0.40000000000000002
  tibia_length: 0.40000000000000002
phase:
  theta_plus: -0.2585309598166376
  theta_minus: 0.44748413777630563
bezier:
  degree: 5
  coefficients:
    q31: [-0.33050626445100828, -0.1017124985820286, 0.025915868297233014, 0.045456088317698054, 0.21140691624002461, 0.43288626872780017]
    q32: [0.43288626872780017, 0.45463195174564452, -0.052328859884369527, -0.93107464989994737, -0.79410391511303891, -0.33050626445100828]
    q41: [0.15530617572758532, -0.0095406184414563999, 0, 3.1217134573261222e-18, 4.3646337222593215e-17, 0.040551304555854831]
    q42: [0.040551304555854831, 0.22939249672460349, 1.8, 1.7999999999999998, 1.2388871606855414, 0.15530617572758532]
properties:
  dtheta_plus: 1.128980481807357
  step_length: 0.54999999999999993
  step_height: -0.050000000000000003
  step_duration: 0.85578518858485886
  speed: 0.64268464485753651
  max_abs_torque: 23.772675792429432
  min_normal_force_mg: 0.74177710097254035
  max_friction_ratio: 0.50001016920861985
  swing_clearance_mid: 0.21718868712692641
  cost_of_transport: 0.16167402505727174
  torque_cost: 136.89479853504204
  zero_dynamics_eigenvalue: 0.4879799444978421
  impact_friction_ratio: 0.35667726961199514
  liftoff_velocity: 0.58793883543468839
provenance:
  command: rcbf gait library --clearance-floor 0.06 --descent-rate 0.1 --speed-min 0.3 --friction 0.5 --torso-max 0.6 --step-first 0.35 --step-spacing 0.05 --step-count 7 --max-seconds 60 --height-min -0.2 --height-max 0.2 --height-spacing 0.05 --out gaits/heights_grid/m20 (step 0.55 m, height -0.05 m, degree 5, started from rabbit_0.55.yaml)
  rcbf_version: 0.1.0
  git: 5f7d850-dirty
  date: 2026-12-22T10:33:51Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 136.895
  max_constraint_violation: 7.49578e-06
  feasible: true
  evaluations: 783
  seconds: 0.125598
  nlopt_status: 3
  settings.step_length: 0.55
  settings.step_height: -0.05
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
  constraint.periodicity: 6.2035e-07
  constraint.eigenvalue: -0.41202
  constraint.phase_velocity: -6.19921
  constraint.torque_q31: -0.992519
  constraint.torque_q32: -0.994977
  constraint.torque_q41: -0.999072
  constraint.torque_q42: -0.974883
  constraint.normal_force: -0.541777
  constraint.friction+: 7.49578e-06
  constraint.friction-: -0.381184
  constraint.torso: -0.88428
  constraint.clearance: 1.17651e-06
  constraint.corner_previous_front: -0.824752
  constraint.corner_current_front: -3.18347
  constraint.clearance_mid: -3.34377
  constraint.swing_descent: -2.20269
  constraint.impact_friction+: -0.806888
  constraint.impact_friction-: -0.134993
  constraint.liftoff: -0.29508
  constraint.speed_min: -1.14228
