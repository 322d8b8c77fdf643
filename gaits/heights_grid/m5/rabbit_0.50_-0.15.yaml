format: rcbf-gait-1
model:
  file: models/rabbit.yaml
  load_mass: 5
  load_position: 0.23999999999999999
  rotor_inertia: false
  femur_length: 0.40000000000000002
  tibia_length: 0.40000000000000002
phase:
  theta_plus: -0.13355231074093676
  theta_minus: 0.5508064439921494
bezier:
  degree: 5
  coefficients:
    q31: [-0.085682586116684625, 0.12759698808059078, 0.11097556365093464, 0.37528414437882224, 0.29507757281740421, 0.31996645864231993]
    q32: [0.31996645864231993, 0.22661839242754228, -0.36926267039866489, -0.48753024991577781, -0.36391808025453021, -0.085682586116684625]
    q41: [0.13685051268414736, -0.046290074583886176, 0, 0.024783335272333167, 0.44250066022368462, 0.69426993263231063]
    q42: [0.69426993263231063, 1.0437674983426628, 1.8, 1.8, 1.0875081037736642, 0.13685051268414736]
properties:
  dtheta_plus: 1.048284965876229
  step_length: 0.5
  step_height: -0.14999999999999999
  step_duration: 0.59683938603548192
  speed: 0.83774632120252723
  max_abs_torque: 24.850074160770976
  min_normal_force_mg: 0.19452036056752064
  max_friction_ratio: 0.4112001686700637
  swing_clearance_mid: 0.23760611975726964
  cost_of_transport: 0.18913718505667118
  torque_cost: 126.04775136653274
  zero_dynamics_eigenvalue: 0.31028392601712923
  impact_friction_ratio: 0.24151515272001434
  liftoff_velocity: 0.75099771758721123
provenance:
  command: rcbf gait library --clearance-floor 0.06 --descent-rate 0.1 --speed-min 0.3 --friction 0.5 --torso-max 0.6 --step-first 0.3 --step-spacing 0.05 --step-count 8 --max-seconds 60 --height-min -0.2 --height-max 0.2 --height-spacing 0.05 --out gaits/heights_grid/m5 (step 0.5 m, height -0.15 m, degree 5, started from rabbit_0.50_-0.10.yaml)
  rcbf_version: 0.1.0
  git: 5f7d850-dirty
  date: 2026-12-22T10:32:31Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 126.047
  max_constraint_violation: 5.87567e-06
  feasible: true
  evaluations: 562
  seconds: 0.134864
  nlopt_status: 3
  settings.step_length: 0.5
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
  constraint.periodicity: -5.87567e-06
  constraint.eigenvalue: -0.589716
  constraint.phase_velocity: -15.4391
  constraint.torque_q31: -0.997545
  constraint.torque_q32: -0.994196
  constraint.torque_q41: -0.983185
  constraint.torque_q42: -0.972554
  constraint.normal_force: 3.28643e-06
  constraint.friction+: -0.0352862
  constraint.friction-: -0.131456
  constraint.torso: -0.806175
  constraint.clearance: -4.92716e-08
  constraint.corner_previous_front: -0.109684
  constraint.corner_current_front: -3.48915
  constraint.clearance_mid: -3.75212
  constraint.swing_descent: -5.31453
  constraint.impact_friction+: -0.720791
  constraint.impact_friction-: -0.251261
  constraint.liftoff: -0.315396
  constraint.speed_min: -1.7925
