format: rcbf-gait-1
model:
  file: models/rabbit.yaml
  load_mass: 10
  load_position: 0.23999999999999999
  rotor_inertia: false
  femur_length: 0.40000000000000002
  tibia_length: 0.40000000000000002
phase:
  theta_plus: -0.11652503041896518
  theta_minus: 0.60188194841605913
bezier:
  degree: 5
  coefficients:
    q31: [-0.069729958460860095, 0.1651152718570672, 0.0094340005275809179, 0.3149603868894319, 0.2379117741631166, 0.26211288666126165]
    q32: [0.26211288666126165, 0.16975863092643145, -0.659634509209029, -0.42832342377128396, -0.37940229220535626, -0.069729958460860095]
    q41: [0.1335938697052361, -0.12577927179725831, 1.6696178654617657e-17, 0.25955878992254766, 0.6555692266588008, 0.90672213713104122]
    q42: [0.90672213713104122, 1.2198625085561614, 1.8, 1.8, 1.199883650265759, 0.1335938697052361]
properties:
  dtheta_plus: 0.91090144702507525
  step_length: 0.49999999999999994
  step_height: -0.20000000000000001
  step_duration: 0.6420802043527587
  speed: 0.77871891488076472
  max_abs_torque: 36.610483952087037
  min_normal_force_mg: 0.19895683392720434
  max_friction_ratio: 0.30765774419456443
  swing_clearance_mid: 0.23729892569510627
  cost_of_transport: 0.28253460691386834
  torque_cost: 233.71070887730261
  zero_dynamics_eigenvalue: 0.24489617924274465
  impact_friction_ratio: 0.19491818528768115
  liftoff_velocity: 0.68004506506926943
provenance:
  command: rcbf gait library --clearance-floor 0.06 --descent-rate 0.1 --speed-min 0.3 --friction 0.5 --torso-max 0.6 --step-first 0.3 --step-spacing 0.05 --step-count 8 --max-seconds 60 --height-min -0.2 --height-max 0.2 --height-spacing 0.05 --out gaits/heights_grid/m10 (step 0.5 m, height -0.2 m, degree 5, started from rabbit_0.50_-0.15.yaml)
  rcbf_version: 0.1.0
  git: 5f7d850-dirty
  date: 2026-12-22T10:33:01Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 233.71
  max_constraint_violation: 9.29737e-06
  feasible: true
  evaluations: 732
  seconds: 0.192322
  nlopt_status: 3
  settings.step_length: 0.5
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
  constraint.periodicity: -9.29737e-06
  constraint.eigenvalue: -0.655104
  constraint.phase_velocity: -11.2669
  constraint.torque_q31: -0.994361
  constraint.torque_q32: -0.98869
  constraint.torque_q41: -0.990832
  constraint.torque_q42: -0.94043
  constraint.normal_force: 9.25539e-06
  constraint.friction+: -0.080659
  constraint.friction-: -0.0940325
  constraint.torso: -0.81068
  constraint.clearance: -3.17603e-07
  constraint.corner_previous_front: -0.022401
  constraint.corner_current_front: -3.86883
  constraint.clearance_mid: -3.74598
  constraint.swing_descent: -6.08142
  constraint.impact_friction+: -0.682082
  constraint.impact_friction-: -0.299446
  constraint.liftoff: -0.257755
  constraint.speed_min: -1.59575
