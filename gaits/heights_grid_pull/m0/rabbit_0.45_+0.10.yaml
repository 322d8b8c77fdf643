format: rcbf-gait-1
model:
  file: models/rabbit.yaml
  load_mass: 0
  rotor_inertia: false
  femur_length: 0.40000000000000002
  tibia_length: 0.40000000000000002
phase:
  theta_plus: -0.33498443681675011
  theta_minus: 0.2786748286088449
bezier:
  degree: 5
  coefficients:
    q31: [-1.0834056971740509, -1.8951202381280923, -0.47995246698619815, 0.30464698893872488, 0.52946119848005224, -0.084409473714227606]
    q32: [-0.084409473714227606, -0.975005617926892, 0.83122294716590084, -1.491883196474679, -1.2270677808129005, -1.0834056971740509]
    q41: [0.99239089635583166, 1.1509036559970498, 7.5852462171112638e-22, 3.6416626467647043e-22, 0, 0.2217169802873751]
    q42: [0.2217169802873751, 0.51410161918608854, 1.8, 1.8, 1.8, 0.99239089635583166]
properties:
  dtheta_plus: 0.46685858472756203
  step_length: 0.45000000000000007
  step_height: 0.10000000000000001
  step_duration: 1.3156528347605865
  speed: 0.34203551887750694
  max_abs_torque: 70.886376112431435
  min_normal_force_mg: 0.77399024329717014
  max_friction_ratio: 0.32017724084066251
  swing_clearance_mid: 0.25000209481262453
  cost_of_transport: 0.61668518980282783
  torque_cost: 4474.0415583757294
  zero_dynamics_eigenvalue: 0.51073987990930292
  impact_friction_ratio: 0.19537348693096482
  liftoff_velocity: 0.13902474153213065
provenance:
  command: rcbf gait library --clearance-floor 0.06 --descent-rate 0.1 --speed-min 0.3 --friction 0.5 --torso-max 0.6 --reach-r1 0.5 --touchdown-forward 0 --contact-pull-mass 200 --step-first 0.3 --step-spacing 0.05 --step-count 8 --max-seconds 60 --height-min -0.2 --height-max 0.2 --height-spacing 0.05 --out gaits/heights_grid_pull --loads 0,5,10,15,20 (load 0 kg) (step 0.45 m, height 0.1 m, degree 5, started from rabbit_0.45_+0.05.yaml)
  rcbf_version: 0.1.0
  git: 36f80cc-dirty
  date: 2026-12-22T13:43:30Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 4474.04
  max_constraint_violation: 1.61819e-07
  feasible: true
  evaluations: 3487
  seconds: 0.883058
  nlopt_status: 3
  settings.step_length: 0.45
  settings.step_height: 0.1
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
  constraint.periodicity: 7.82653e-08
  constraint.eigenvalue: -0.38926
  constraint.phase_velocity: -1.03866
  constraint.torque_q31: -0.882413
  constraint.torque_q32: -0.912178
  constraint.torque_q41: -0.776672
  constraint.torque_q42: -0.986096
  constraint.normal_force: -0.57399
  constraint.friction+: -0.343666
  constraint.friction-: -0.215064
  constraint.torso: -4.08365e-08
  constraint.contact_pull: -0.260089
  constraint.reach: -4.25231e-06
  constraint.clearance: 1.61819e-07
  constraint.corner_current_back: -4.52528
  constraint.corner_target_near: -2.74667
  constraint.clearance_mid: -4.00004
  constraint.swing_descent: -20.6799
  constraint.touchdown_forward: -8.24815
  constraint.impact_friction+: -0.298974
  constraint.impact_friction-: -0.68247
  constraint.liftoff: -0.231924
  constraint.speed_min: -0.140116
