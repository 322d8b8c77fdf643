format: rcbf-gait-1
model:
  file: models/rabbit.yaml
  load_mass: 15
  load_position: 0.23999999999999999
  rotor_inertia: false
  femur_length: 0.40000000000000002
  tibia_length: 0.40000000000000002
phase:
  theta_plus: -0.080114115170212691
  theta_minus: 0.44739967918234147
bezier:
  degree: 5
  coefficients:
    q31: [-0.0021983520574221094, 0.17149256430689647, -0.039884317812211946, 0.32579917692704746, 0.074992590356038891, -0.016376884679451503]
    q32: [-0.016376884679451503, -0.21193931879193964, -0.83167568756273691, -0.26269439201187084, -0.22537397004344828, -0.0021983520574221094]
    q41: [0.11219845777165749, -0.18930049476117367, 0, 0.30895761630010277, 0.86330941171420561, 1.1955831117208247]
    q42: [1.1955831117208247, 1.6159561384168994, 1.8, 1.8, 1.0378729219197202, 0.11219845777165749]
properties:
  dtheta_plus: 0.50328387854881718
  step_length: 0.35000000000000003
  step_height: -0.20000000000000001
  step_duration: 0.72687151440618947
  speed: 0.48151563661967012
  max_abs_torque: 27.290697533299273
  min_normal_force_mg: 0.19899264769756297
  max_friction_ratio: 0.24428412329097388
  swing_clearance_mid: 0.24542271812351835
  cost_of_transport: 0.42433284765865381
  torque_cost: 374.98697585536343
  zero_dynamics_eigenvalue: 0.2079169749764134
  impact_friction_ratio: 0.13250107335670341
  liftoff_velocity: 0.60397086739123451
provenance:
  command: rcbf gait library --clearance-floor 0.06 --descent-rate 0.1 --speed-min 0.3 --friction 0.5 --torso-max 0.6 --step-first 0.35 --step-spacing 0.05 --step-count 7 --max-seconds 60 --height-min -0.2 --height-max 0.2 --height-spacing 0.05 --out gaits/heights_grid/m15 (step 0.35 m, height -0.2 m, degree 5, started from rabbit_0.35_-0.15.yaml)
  rcbf_version: 0.1.0
  git: 5f7d850-dirty
  date: 2026-12-22T10:33:20Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 374.986
  max_constraint_violation: 7.46446e-06
  feasible: true
  evaluations: 3096
  seconds: 0.757996
  nlopt_status: 3
  settings.step_length: 0.35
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
  constraint.periodicity: -3.00296e-06
  constraint.eigenvalue: -0.692083
  constraint.phase_velocity: -2.81426
  constraint.torque_q31: -0.992387
  constraint.torque_q32: -0.989807
  constraint.torque_q41: -0.986929
  constraint.torque_q42: -0.966899
  constraint.normal_force: 7.46446e-06
  constraint.friction+: -0.109409
  constraint.friction-: -0.0511416
  constraint.torso: -0.743514
  constraint.clearance: -1.10403e-06
  constraint.corner_previous_front: -0.180601
  constraint.corner_current_front: -3.32222
  constraint.clearance_mid: -3.90845
  constraint.swing_descent: -8.94881
  constraint.impact_friction+: -0.627021
  constraint.impact_friction-: -0.364315
  constraint.liftoff: -0.305814
  constraint.speed_min: -0.605055
