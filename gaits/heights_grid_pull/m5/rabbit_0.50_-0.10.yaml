format: rcbf-gait-1
model:
  file: models/rabbit.yaml
  load_mass: 5
  load_position: 0.23999999999999999
  rotor_inertia: false
  femur_length: 0.40000000000000002
  tibia_length: 0.40000000000000002
phase:
  theta_plus: -0.25878161772278763
  theta_minus: 0.41330289733140463
bezier:
  degree: 5
  coefficients:
    q31: [-0.16307021216451478, -0.14156878339623652, -0.26726715863512679, 0.69172904283976977, 0.070539025045149029, 0.11507198306418126]
    q32: [0.11507198306418126, 0.089981012698823637, -0.79701809394723833, -0.13845303913698476, -0.2554365539004102, -0.16307021216451478]
    q41: [0.022514681140370144, 0.012806735109948616, 0, 0.070050924879470552, 0.69512682387608804, 0.81039932079136257]
    q42: [0.81039932079136257, 0.83855858680634476, 1.6200411400327848, 0.76879804148864828, 6.8980245642022084e-20, 0.022514681140370144]
properties:
  dtheta_plus: 0.83827831933528751
  step_length: 0.50000000000000011
  step_height: -0.10000000000000001
  step_duration: 1.4337868915340917
  speed: 0.34872685958582111
  max_abs_torque: 54.844068572048222
  min_normal_force_mg: 0.9051519370327108
  max_friction_ratio: 0.5000030712840533
  swing_clearance_mid: 0.075409132339189722
  cost_of_transport: 0.22913484586602875
  torque_cost: 1796.878801774053
  zero_dynamics_eigenvalue: 0.52676078016749261
  impact_friction_ratio: 0.21544350717994204
  liftoff_velocity: 0.39382675942022094
provenance:
  command: rcbf gait library --clearance-floor 0.06 --descent-rate 0.1 --speed-min 0.3 --friction 0.5 --torso-max 0.6 --reach-r1 0.5 --touchdown-forward 0 --contact-pull-mass 200 --step-first 0.3 --step-spacing 0.05 --step-count 8 --max-seconds 60 --height-min -0.2 --height-max 0.2 --height-spacing 0.05 --out gaits/heights_grid_pull --loads 0,5,10,15,20 (load 5 kg) (step 0.5 m, height -0.1 m, degree 5, started from rabbit_0.50_-0.05.yaml)
  rcbf_version: 0.1.0
  git: 36f80cc-dirty
  date: 2026-12-22T13:42:05Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 1796.88
  max_constraint_violation: 3.10545e-06
  feasible: true
  evaluations: 4029
  seconds: 1.03343
  nlopt_status: 3
  settings.step_length: 0.5
  settings.step_height: -0.1
  settings.stone_width: 0.05
  settings.corner_clearance: 0.02
  settings.speed: free
  settings.reach_R1: 0.5
  settings.speed_min: 0.3
  settings.contact_pull_mass: 200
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
  constraint.periodicity: 2.07151e-07
  constraint.eigenvalue: -0.373239
  constraint.phase_velocity: -1.26364e-05
  constraint.torque_q31: -0.943702
  constraint.torque_q32: -0.980593
  constraint.torque_q41: -0.866487
  constraint.torque_q42: -0.986107
  constraint.normal_force: -0.705276
  constraint.friction+: 3.10545e-06
  constraint.friction-: -0.371921
  constraint.torso: -0.64691
  constraint.contact_pull: 1.89617e-07
  constraint.reach: -0.358126
  constraint.clearance: 7.57309e-07
  constraint.corner_previous_front: -3.66928e-08
  constraint.corner_current_front: -1.23961
  constraint.clearance_mid: -0.508183
  constraint.swing_descent: -5.25323
  constraint.touchdown_forward: -1.62871
  constraint.impact_friction+: -0.699396
  constraint.impact_friction-: -0.278174
  constraint.liftoff: -0.257983
  constraint.speed_min: -0.162419
