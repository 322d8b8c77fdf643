format: rcbf-gait-1
model:
  file: models/rabbit.yaml
  load_mass: 15
  load_position: 0.23999999999999999
  rotor_inertia: false
  femur_length: 0.40000000000000002
  tibia_length: 0.40000000000000002
phase:
  theta_plus: -0.14844322494677625
  theta_minus: 0.44848650653717909
bezier:
  degree: 5
  coefficients:
    q31: [-0.14500154584830566, 0.071165992634071307, 0.05065647112448482, 0.15484340341242794, 0.19644397451552709, 0.21761732224824534]
    q32: [0.21761732224824534, 0.093287602674049799, -0.44741485655527924, -0.78671583596603967, -0.46260333138624249, -0.14500154584830566]
    q41: [0.12134720271207271, -0.067373478173534743, 1.5978678438589528e-18, 0, 0.30887130716107242, 0.5899689294868814]
    q42: [0.5899689294868814, 1.022418618790518, 1.8, 1.8, 1.017328662787202, 0.12134720271207271]
properties:
  dtheta_plus: 0.97753309153252077
  step_length: 0.45000000000000001
  step_height: -0.10000000000000001
  step_duration: 0.61150051500718727
  speed: 0.73589471955671359
  max_abs_torque: 17.766686317357866
  min_normal_force_mg: 0.18947013642528099
  max_friction_ratio: 0.33351535373568331
  swing_clearance_mid: 0.22329817256270826
  cost_of_transport: 0.17424812443825011
  torque_cost: 94.598923843307773
  zero_dynamics_eigenvalue: 0.36555421532399929
  impact_friction_ratio: 0.22792115266190319
  liftoff_velocity: 0.76671726042124311
provenance:
  command: rcbf gait library --clearance-floor 0.06 --descent-rate 0.1 --speed-min 0.3 --friction 0.5 --torso-max 0.6 --step-first 0.35 --step-spacing 0.05 --step-count 7 --max-seconds 60 --height-min -0.2 --height-max 0.2 --height-spacing 0.05 --out gaits/heights_grid/m15 (step 0.45 m, height -0.1 m, degree 5, started from rabbit_0.45_-0.05.yaml)
  rcbf_version: 0.1.0
  git: 5f7d850-dirty
  date: 2026-12-22T10:33:27Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 94.5982
  max_constraint_violation: 9.67858e-06
  feasible: true
  evaluations: 629
  seconds: 0.290216
  nlopt_status: 3
  settings.step_length: 0.45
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
  constraint.periodicity: -9.67858e-06
  constraint.eigenvalue: -0.534446
  constraint.phase_velocity: -11.0185
  constraint.torque_q31: -0.998294
  constraint.torque_q32: -0.992148
  constraint.torque_q41: -0.99512
  constraint.torque_q42: -0.985971
  constraint.normal_force: 9.16745e-06
  constraint.friction+: -0.0473108
  constraint.friction-: -0.148918
  constraint.torso: -0.893141
  constraint.clearance: -5.18988e-07
  constraint.corner_previous_front: -0.221642
  constraint.corner_current_front: -3.35736
  constraint.clearance_mid: -3.46596
  constraint.swing_descent: -4.87789
  constraint.impact_friction+: -0.70972
  constraint.impact_friction-: -0.265276
  constraint.liftoff: -0.375318
  constraint.speed_min: -1.453
