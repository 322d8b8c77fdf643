format: rcbf-gait-1
model:
  file: models/rabbit.yaml
  load_mass: 5
  load_position: 0.23999999999999999
  rotor_inertia: false
  femur_length: 0.40000000000000002
  tibia_length: 0.40000000000000002
phase:
  theta_plus: -0.13354343295184085
  theta_minus: 0.55081381954657582
bezier:
  degree: 5
  coefficients:
    q31: [-0.085666960013537519, 0.12763633129170468, 0.11099424927714542, 0.37532778206876122, 0.29509396124745102, 0.31999846697101247]
    q32: [0.31999846697101247, 0.22670036802512644, -0.36920879775297549, -0.48746666971614505, -0.36391285403736956, -0.085666960013537519]
    q41: [0.13685389029007197, -0.046289401997703511, 0, 0.024769941073352182, 0.44248877181012269, 0.69423754131780535]
    q42: [0.69423754131780535, 1.0436809960074447, 1.8, 1.8, 1.0875303385436794, 0.13685389029007197]
properties:
  dtheta_plus: 1.048401340580464
  step_length: 0.5
  step_height: -0.14999999999999999
  step_duration: 0.59678696820961019
  speed: 0.83781990330657552
  max_abs_torque: 24.852826337365393
  min_normal_force_mg: 0.19452087607725224
  max_friction_ratio: 0.4112804692914373
  swing_clearance_mid: 0.23760858521072162
  cost_of_transport: 0.18914073890634858
  torque_cost: 126.04774661185961
  zero_dynamics_eigenvalue: 0.31030614752186869
  impact_friction_ratio: 0.24151431243428992
  liftoff_velocity: 0.75101924805062847
provenance:
  command: rcbf gait library --clearance-floor 0.06 --descent-rate 0.1 --speed-min 0.3 --friction 0.5 --torso-max 0.6 --reach-r1 0.5 --step-first 0.3 --step-spacing 0.05 --step-count 8 --max-seconds 60 --height-min -0.2 --height-max 0.2 --height-spacing 0.05 --out gaits/heights_grid --loads 0,5,10,15,20 (load 5 kg) (step 0.5 m, height -0.15 m, degree 5, started from rabbit_0.50_-0.10.yaml)
  rcbf_version: 0.1.0
  git: 1323ce1-dirty
  date: 2026-12-22T11:14:23Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 126.047
  max_constraint_violation: 5.86876e-06
  feasible: true
  evaluations: 647
  seconds: 0.106502
  nlopt_status: 3
  settings.step_length: 0.5
  settings.step_height: -0.15
  settings.stone_width: 0.05
  settings.corner_clearance: 0.02
  settings.speed: free
  settings.reach_R1: 0.5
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
  constraint.periodicity: -5.86876e-06
  constraint.eigenvalue: -0.589694
  constraint.phase_velocity: -15.4431
  constraint.torque_q31: -0.997546
  constraint.torque_q32: -0.994192
  constraint.torque_q41: -0.983192
  constraint.torque_q42: -0.972548
  constraint.normal_force: 3.28473e-06
  constraint.friction+: -0.0352528
  constraint.friction-: -0.131465
  constraint.torso: -0.806161
  constraint.reach: -0.4
  constraint.clearance: -4.92742e-08
  constraint.corner_previous_front: -0.109681
  constraint.corner_current_front: -3.4891
  constraint.clearance_mid: -3.75217
  constraint.swing_descent: -5.31449
  constraint.impact_friction+: -0.720791
  constraint.impact_friction-: -0.251262
  constraint.liftoff: -0.315395
  constraint.speed_min: -1.79275
