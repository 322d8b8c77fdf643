format: rcbf-gait-1
model:
  file: models/rabbit.yaml
  load_mass: 5
  load_position: 0.23999999999999999
  rotor_inertia: false
  femur_length: 0.40000000000000002
  tibia_length: 0.40000000000000002
phase:
  theta_plus: -0.11911361820416923
  theta_minus: 0.65519119468647546
bezier:
  degree: 5
  coefficients:
    q31: [-0.050185038710589408, 0.17842134055261449, 0.15413763241756323, 0.4083964733682236, 0.37460104102462488, 0.42896094150544051]
    q32: [0.42896094150544051, 0.37147906051356694, -0.3062957614277278, -0.37079371634786268, -0.34543027017617983, -0.050185038710589408]
    q41: [0.1415769995283335, -0.049493014027509302, 0, 0.18244700517741702, 0.5190807785431597, 0.73189466487756305]
    q42: [0.73189466487756305, 1.0095319444161539, 1.8, 1.8, 1.22096175199118, 0.1415769995283335]
properties:
  dtheta_plus: 1.1414422608988348
  step_length: 0.55000000000000004
  step_height: -0.20000000000000001
  step_duration: 0.57991046666512869
  speed: 0.94842226794571627
  max_abs_torque: 36.35893230273394
  min_normal_force_mg: 0.19873739488320635
  max_friction_ratio: 0.33553006159002874
  swing_clearance_mid: 0.24732222650908045
  cost_of_transport: 0.23141405018866312
  torque_cost: 183.45129702111726
  zero_dynamics_eigenvalue: 0.27911329647744232
  impact_friction_ratio: 0.23040939696971161
  liftoff_velocity: 0.72604336376430467
provenance:
  command: rcbf gait library --clearance-floor 0.06 --descent-rate 0.1 --speed-min 0.3 --friction 0.5 --torso-max 0.6 --step-first 0.3 --step-spacing 0.05 --step-count 8 --max-seconds 60 --height-min -0.2 --height-max 0.2 --height-spacing 0.05 --out gaits/heights_grid/m5 (step 0.55 m, height -0.2 m, degree 5, started from rabbit_0.55_-0.15.yaml)
  rcbf_version: 0.1.0
  git: 5f7d850-dirty
  date: 2026-12-22T10:32:33Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 183.451
  max_constraint_violation: 5.8794e-06
  feasible: true
  evaluations: 614
  seconds: 0.313651
  nlopt_status: 3
  settings.step_length: 0.55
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
  constraint.periodicity: -5.8794e-06
  constraint.eigenvalue: -0.620887
  constraint.phase_velocity: -20.3358
  constraint.torque_q31: -0.9954
  constraint.torque_q32: -0.990881
  constraint.torque_q41: -0.992964
  constraint.torque_q42: -0.941246
  constraint.normal_force: 3.64628e-06
  constraint.friction+: -0.0552667
  constraint.friction-: -0.116059
  constraint.torso: -0.767138
  constraint.clearance: -6.57711e-08
  constraint.corner_previous_front: -0.028467
  constraint.corner_current_front: -3.73089
  constraint.clearance_mid: -3.94644
  constraint.swing_descent: -5.53636
  constraint.impact_friction+: -0.711761
  constraint.impact_friction-: -0.262707
  constraint.liftoff: -0.261616
  constraint.speed_min: -2.16142
