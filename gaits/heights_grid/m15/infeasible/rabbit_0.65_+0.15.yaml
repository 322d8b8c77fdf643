format: rcbf-gait-1
model:
  file: models/rabbit.yaml
  load_mass: 15
  load_position: 0.23999999999999999
  rotor_inertia: false
  femur_length: 0.40000000000000002
  tibia_length: 0.40000000000000002
phase:
  theta_plus: -0.50777066407792903
  theta_minus: 0.42493890858785638
bezier:
  degree: 5
  coefficients:
    q31: [-1.4009071568664884, -2.3101602662104228, -0.80950393807408272, 0.52885891691075004, 0.44667146011340764, 0.059799921978324067]
    q32: [0.059799921978324067, -0.56665992610845206, 1.4999999999260227, -1.5, -1.4999999999962965, -1.4009071568664884]
    q41: [1.2000012, 1.8692388047727517, 0, 1.5702823110410749, 1.6767579222944829e-11, 0.14400618764194578]
    q42: [0.14400618764194578, 0.36437061942396493, 1.7999999999247605, 1.5582223621443863, 0.83370976364139993, 1.2000012]
properties:
  dtheta_plus: 0.71193891549442156
  step_length: 0.64999999999999991
  step_height: 0.14999999999999999
  step_duration: 321786.42532589153
  speed: 2.0199733389676329e-06
  max_abs_torque: 147.09972814125595
  min_normal_force_mg: 0.80448022838898026
  max_friction_ratio: 0.54885777144013115
  swing_clearance_mid: 0.10892967953275301
  cost_of_transport: 1.2127357694991792
  torque_cost: 5984227484.7352238
  zero_dynamics_eigenvalue: 0.35247225756793787
  impact_friction_ratio: 0.50026026840417726
  liftoff_velocity: 0.053984789649219156
provenance:
  command: rcbf gait library --clearance-floor 0.06 --descent-rate 0.1 --speed-min 0.3 --friction 0.5 --torso-max 0.6 --step-first 0.35 --step-spacing 0.05 --step-count 7 --max-seconds 60 --height-min -0.2 --height-max 0.2 --height-spacing 0.05 --out gaits/heights_grid/m15 (step 0.65 m, height 0.15 m, degree 5, started from rabbit_0.65_+0.10.yaml)
  rcbf_version: 0.1.0
  git: 5f7d850-dirty
  date: 2026-12-22T10:33:35Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 23582
  max_constraint_violation: 0.144215
  feasible: false
  evaluations: 2141
  seconds: 0.368254
  nlopt_status: 3
  settings.step_length: 0.65
  settings.step_height: 0.15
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
  constraint.periodicity: -0.0320832
  constraint.eigenvalue: -0.547528
  constraint.phase_velocity: -0.0361898
  constraint.torque_q31: 0.0407945
  constraint.torque_q32: -0.590998
  constraint.torque_q41: 0.00353314
  constraint.torque_q42: -0.966814
  constraint.normal_force: -0.461218
  constraint.friction+: -0.0497052
  constraint.friction-: 0.144215
  constraint.torso: 0.013156
  constraint.clearance: 0.00456428
  constraint.corner_current_back: -1.70052
  constraint.corner_target_near: -2.98917
  constraint.clearance_mid: -1.17859
  constraint.swing_descent: -12.1034
  constraint.impact_friction+: 0.000232767
  constraint.impact_friction-: -0.894567
  constraint.liftoff: -0.0526592
  constraint.speed_min: -0.292036
