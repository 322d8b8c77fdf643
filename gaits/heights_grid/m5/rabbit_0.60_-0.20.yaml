format: rcbf-gait-1
model:
  file: models/rabbit.yaml
  load_mass: 5
  load_position: 0.23999999999999999
  rotor_inertia: false
  femur_length: 0.40000000000000002
  tibia_length: 0.40000000000000002
phase:
  theta_plus: -0.12889603280166675
  theta_minus: 0.6991787250879129
bezier:
  degree: 5
  coefficients:
    q31: [-0.043721563111020434, 0.1811820041650343, 0.224454179791406, 0.51514560861369407, 0.5067493619413419, 0.591199828680956]
    q32: [0.591199828680956, 0.52649403693258812, -0.1107490481560007, -0.34954978535499326, -0.34388828415952777, -0.043721563111020434]
    q41: [0.13610717111161058, -0.013509359011067867, 0, 0.015744736033293145, 0.34009881218503357, 0.52241390330681703]
    q42: [0.52241390330681703, 0.83361585100219049, 1.8, 1.7999999999999998, 1.2601711698257057, 0.13610717111161058]
properties:
  dtheta_plus: 1.3015752951188748
  step_length: 0.60000000000000009
  step_height: -0.20000000000000001
  step_duration: 0.56078323091425109
  speed: 1.0699321358483089
  max_abs_torque: 36.899803085642404
  min_normal_force_mg: 0.19691476996100837
  max_friction_ratio: 0.41083491932465149
  swing_clearance_mid: 0.25551890040444131
  cost_of_transport: 0.2013429508376515
  torque_cost: 150.29321257351467
  zero_dynamics_eigenvalue: 0.30233739929432346
  impact_friction_ratio: 0.25601598052650643
  liftoff_velocity: 0.77460720789082715
provenance:
  command: rcbf gait library --clearance-floor 0.06 --descent-rate 0.1 --speed-min 0.3 --friction 0.5 --torso-max 0.6 --step-first 0.3 --step-spacing 0.05 --step-count 8 --max-seconds 60 --height-min -0.2 --height-max 0.2 --height-spacing 0.05 --out gaits/heights_grid/m5 (step 0.6 m, height -0.2 m, degree 5, started from rabbit_0.60_-0.15.yaml)
  rcbf_version: 0.1.0
  git: 5f7d850-dirty
  date: 2026-12-22T10:32:38Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 150.293
  max_constraint_violation: 8.01785e-06
  feasible: true
  evaluations: 623
  seconds: 0.154092
  nlopt_status: 3
  settings.step_length: 0.6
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
  constraint.periodicity: -8.01785e-06
  constraint.eigenvalue: -0.597663
  constraint.phase_velocity: -27.8185
  constraint.torque_q31: -0.996105
  constraint.torque_q32: -0.994541
  constraint.torque_q41: -0.990495
  constraint.torque_q42: -0.939484
  constraint.normal_force: 5.14958e-06
  constraint.friction+: -0.0263643
  constraint.friction-: -0.131932
  constraint.torso: -0.74462
  constraint.clearance: -3.35077e-07
  constraint.corner_previous_front: -0.0445299
  constraint.corner_current_front: -3.74576
  constraint.clearance_mid: -4.11038
  constraint.swing_descent: -4.99116
  constraint.impact_friction+: -0.732395
  constraint.impact_friction-: -0.236361
  constraint.liftoff: -0.271805
  constraint.speed_min: -2.56646
