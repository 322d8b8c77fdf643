format: rcbf-gait-1
model:
  file: models/rabbit.yaml
  load_mass: 10
  load_position: 0.23999999999999999
  rotor_inertia: false
  femur_length: 0.40000000000000002
  tibia_length: 0.40000000000000002
phase:
  theta_plus: -0.39382793900515334
  theta_minus: 0.32568301185830167
bezier:
  degree: 5
  coefficients:
    q31: [-1.099172426768908, -1.4042417013486723, -0.60487680787250087, 0.51359996337058245, -0.15314346107267249, -0.11126639095193769]
    q32: [-0.11126639095193769, -0.34593776075774224, -0.29825995226872454, -0.69494967524588047, -1.5, -1.099172426768908]
    q41: [0.58144580529533296, 0.88555146092324, 0, 2.0506342519429807e-16, 6.2448520475859993e-19, 0.044655635388302396]
    q42: [0.044655635388302396, 0.19590176436454643, 1.7999999999999996, 1.7999999999999949, 1.5814509602827835, 0.58144580529533296]
properties:
  dtheta_plus: 0.79815816188058952
  step_length: 0.55000000000000016
  step_height: 0.050000000000000003
  step_duration: 1.2996333505813942
  speed: 0.42319628051554409
  max_abs_torque: 61.329198120359131
  min_normal_force_mg: 0.78728054850158591
  max_friction_ratio: 0.49999996165305893
  swing_clearance_mid: 0.21309480280166679
  cost_of_transport: 0.30145152487034121
  torque_cost: 2123.8786099602239
  zero_dynamics_eigenvalue: 0.48331720586790838
  impact_friction_ratio: 0.30668132218096994
  liftoff_velocity: 0.25893133277884639
provenance:
  command: rcbf gait library --clearance-floor 0.06 --descent-rate 0.1 --friction 0.5 --step-first 0.3 --step-spacing 0.05 --step-count 8 --max-seconds 60 --height-min -0.2 --height-max 0.2 --height-spacing 0.05 --out /tmp/heights_m10f (step 0.55 m, height 0.05 m, degree 5, started from rabbit_0.55.yaml)
  rcbf_version: 0.1.0
  git: 1920049-dirty
  date: 2026-12-22T08:05:36Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 2123.87
  max_constraint_violation: 2.6665e-06
  feasible: true
  evaluations: 734
  seconds: 0.137705
  nlopt_status: 3
  settings.step_length: 0.55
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
  constraint.periodicity: -2.6665e-06
  constraint.eigenvalue: -0.416683
  constraint.phase_velocity: -1.60853
  constraint.torque_q31: -0.83283
  constraint.torque_q32: -0.96839
  constraint.torque_q41: -0.928196
  constraint.torque_q42: -0.991544
  constraint.normal_force: -0.58728
  constraint.friction+: 4.09375e-07
  constraint.friction-: -0.326769
  constraint.clearance: 7.11687e-10
  constraint.corner_current_back: -3.94073
  constraint.corner_target_near: -7.44651e-09
  constraint.clearance_mid: -3.2619
  constraint.swing_descent: -8.54504
  constraint.impact_friction+: -0.771228
  constraint.impact_friction-: -0.184822
  constraint.liftoff: -0.201743
