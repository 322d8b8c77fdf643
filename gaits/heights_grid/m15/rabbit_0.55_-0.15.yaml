format: rcbf-gait-1
model:
  file: models/rabbit.yaml
  load_mass: 15
  load_position: 0.23999999999999999
  rotor_inertia: false
  femur_length: 0.40000000000000002
  tibia_length: 0.40000000000000002
phase:
  theta_plus: -0.15296039306284942
  theta_minus: 0.59034715807878968
bezier:
  degree: 5
  coefficients:
    q31: [-0.1229599051400216, 0.097053384765475634, 0.051708292294100774, 0.30142232377397127, 0.33369953200546554, 0.4031691852400045]
    q32: [0.4031691852400045, 0.28540240283519147, -0.40817396708992298, -0.62724931285158125, -0.46909833461476863, -0.1229599051400216]
    q41: [0.11991767866480642, -0.058211971712975055, 5.3656681505169447e-17, 1.1809292872477935e-16, 0.32043785813999476, 0.55427460018803254]
    q42: [0.55427460018803254, 0.95906625575872662, 1.8, 1.8, 1.1980247454758697, 0.11991767866480642]
properties:
  dtheta_plus: 1.1206978608973557
  step_length: 0.55000000000000004
  step_height: -0.14999999999999999
  step_duration: 0.60852474977414817
  speed: 0.9038251939697286
  max_abs_torque: 31.909060708208891
  min_normal_force_mg: 0.19872966710707143
  max_friction_ratio: 0.35625121130233206
  swing_clearance_mid: 0.23704336208295862
  cost_of_transport: 0.20135147320567295
  torque_cost: 132.81885999207691
  zero_dynamics_eigenvalue: 0.31930123941524613
  impact_friction_ratio: 0.24167162448808122
  liftoff_velocity: 0.77607210923423064
provenance:
  command: rcbf gait library --clearance-floor 0.06 --descent-rate 0.1 --speed-min 0.3 --friction 0.5 --torso-max 0.6 --step-first 0.35 --step-spacing 0.05 --step-count 7 --max-seconds 60 --height-min -0.2 --height-max 0.2 --height-spacing 0.05 --out gaits/heights_grid/m15 (step 0.55 m, height -0.15 m, degree 5, started from rabbit_0.55_-0.10.yaml)
  rcbf_version: 0.1.0
  git: 5f7d850-dirty
  date: 2026-12-22T10:33:31Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 132.818
  max_constraint_violation: 8.79333e-06
  feasible: true
  evaluations: 563
  seconds: 0.0962198
  nlopt_status: 3
  settings.step_length: 0.55
  settings.step_height: -0.15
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
  constraint.periodicity: -8.79333e-06
  constraint.eigenvalue: -0.580699
  constraint.phase_velocity: -17.2127
  constraint.torque_q31: -0.997229
  constraint.torque_q32: -0.993575
  constraint.torque_q41: -0.992174
  constraint.torque_q42: -0.954747
  constraint.normal_force: 6.69491e-06
  constraint.friction+: -0.0462958
  constraint.friction-: -0.139684
  constraint.torso: -0.850068
  constraint.clearance: -4.15469e-07
  constraint.corner_previous_front: -0.092168
  constraint.corner_current_front: -3.68166
  constraint.clearance_mid: -3.74087
  constraint.swing_descent: -4.54364
  constraint.impact_friction+: -0.720918
  constraint.impact_friction-: -0.2511
  constraint.liftoff: -0.307699
  constraint.speed_min: -2.01277
