format: rcbf-gait-1
model:
  file: models/rabbit.yaml
  load_mass: 5
  load_position: 0.23999999999999999
  rotor_inertia: false
  femur_length: 0.40000000000000002
  tibia_length: 0.40000000000000002
phase:
  theta_plus: -0.18768374371619734
  theta_minus: 0.38983562146280681
bezier:
  degree: 5
  coefficients:
    q31: [-0.20243565025403659, 0.026940773237591198, 0.11123639784839565, 0.12534166643194519, 0.29479158190712285, 0.32324035717609306]
    q32: [0.32324035717609306, 0.22767861249200422, -0.21270034003780808, -0.79498477569105674, -0.52209101305351091, -0.20243565025403659]
    q41: [0.16684151699605554, -0.036084263307356951, 1.5188690407698694e-17, 0, 0.014793213927365656, 0.27052823249380448]
    q42: [0.27052823249380448, 0.66922410016726164, 1.8, 1.8, 1.0623549015439731, 0.16684151699605554]
properties:
  dtheta_plus: 1.0978676089884662
  step_length: 0.45000000000000007
  step_height: -0.050000000000000003
  step_duration: 0.62796477096370551
  speed: 0.71660070884137017
  max_abs_torque: 12.368953489390679
  min_normal_force_mg: 0.31576384494742982
  max_friction_ratio: 0.50002459210758909
  swing_clearance_mid: 0.21648406687468111
  cost_of_transport: 0.12022423745483297
  torque_cost: 60.975804078429142
  zero_dynamics_eigenvalue: 0.49905753807880954
  impact_friction_ratio: 0.33405710123633597
  liftoff_velocity: 0.67718969516133665
provenance:
  command: rcbf gait library --clearance-floor 0.06 --descent-rate 0.1 --speed-min 0.3 --friction 0.5 --torso-max 0.6 --step-first 0.3 --step-spacing 0.05 --step-count 8 --max-seconds 60 --height-min -0.2 --height-max 0.2 --height-spacing 0.05 --out gaits/heights_grid/m5 (step 0.45 m, height -0.05 m, degree 5, started from rabbit_0.45.yaml)
  rcbf_version: 0.1.0
  git: 5f7d850-dirty
  date: 2026-12-22T10:32:27Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 60.9758
  max_constraint_violation: 7.72288e-06
  feasible: true
  evaluations: 630
  seconds: 0.147473
  nlopt_status: 3
  settings.step_length: 0.45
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
  constraint.periodicity: 5.25408e-07
  constraint.eigenvalue: -0.400942
  constraint.phase_velocity: -10.6108
  constraint.torque_q31: -0.997291
  constraint.torque_q32: -0.997986
  constraint.torque_q41: -0.99932
  constraint.torque_q42: -0.9932
  constraint.normal_force: -0.115764
  constraint.friction+: 7.72288e-06
  constraint.friction-: -0.315772
  constraint.torso: -0.880439
  constraint.clearance: 8.20486e-07
  constraint.corner_previous_front: -0.52881
  constraint.corner_current_front: -3.06573
  constraint.clearance_mid: -3.32968
  constraint.swing_descent: -3.48061
  constraint.impact_friction+: -0.791084
  constraint.impact_friction-: -0.157393
  constraint.liftoff: -0.390277
  constraint.speed_min: -1.38867
