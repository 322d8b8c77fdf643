format: rcbf-gait-1
model:
  file: models/rabbit.yaml
  load_mass: 0
  rotor_inertia: false
  femur_length: 0.40000000000000002
  tibia_length: 0.40000000000000002
phase:
  theta_plus: -0.18995713515418555
  theta_minus: 0.52919426854529028
bezier:
  degree: 5
  coefficients:
    q31: [-0.20111576221573879, 0.014053849463502355, 0.17949217232925327, 0.23192215953819573, 0.3895381732933218, 0.45131004175293515]
    q32: [0.45131004175293515, 0.33675046860137492, -0.077025193247347398, -0.70626976892944049, -0.50676673072439482, -0.20111576221573879]
    q41: [0.16282964456281232, 0.003012426422905029, 3.1104743889072417e-17, 0, 0.072103651469291402, 0.29628084402441612]
    q42: [0.29628084402441612, 0.71724699413674842, 1.7999999999999994, 1.8, 1.1201443017022041, 0.16282964456281232]
properties:
  dtheta_plus: 1.2235007967628586
  step_length: 0.55000000000000004
  step_height: -0.10000000000000001
  step_duration: 0.61994062310280262
  speed: 0.88718173886920049
  max_abs_torque: 17.490464376450443
  min_normal_force_mg: 0.20000012158257599
  max_friction_ratio: 0.500045698071101
  swing_clearance_mid: 0.23282420989891733
  cost_of_transport: 0.12727003604401299
  torque_cost: 75.176620950088449
  zero_dynamics_eigenvalue: 0.38592376487792568
  impact_friction_ratio: 0.346563315943968
  liftoff_velocity: 0.76518892145404471
provenance:
  command: rcbf gait library --clearance-floor 0.06 --descent-rate 0.1 --speed-min 0.3 --friction 0.5 --torso-max 0.6 --step-first 0.3 --step-spacing 0.05 --step-count 8 --max-seconds 60 --height-min -0.2 --height-max 0.2 --height-spacing 0.05 --out gaits/heights_grid/m0 (step 0.55 m, height -0.1 m, degree 5, started from rabbit_0.55_-0.05.yaml)
  rcbf_version: 0.1.0
  git: 5f7d850-dirty
  date: 2026-12-22T10:32:01Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 75.1766
  max_constraint_violation: 9.17153e-06
  feasible: true
  evaluations: 562
  seconds: 0.138713
  nlopt_status: 3
  settings.step_length: 0.55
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
  constraint.periodicity: 7.74093e-07
  constraint.eigenvalue: -0.514076
  constraint.phase_velocity: -17.542
  constraint.torque_q31: -0.996383
  constraint.torque_q32: -0.997203
  constraint.torque_q41: -0.999272
  constraint.torque_q42: -0.986404
  constraint.normal_force: -3.5002e-07
  constraint.friction+: 9.17153e-06
  constraint.friction-: -0.20001
  constraint.torso: -0.882906
  constraint.clearance: 7.96464e-07
  constraint.corner_previous_front: -0.307996
  constraint.corner_current_front: -3.32146
  constraint.clearance_mid: -3.65648
  constraint.swing_descent: -3.78974
  constraint.impact_friction+: -0.799889
  constraint.impact_friction-: -0.144977
  constraint.liftoff: -0.343076
  constraint.speed_min: -1.95727
