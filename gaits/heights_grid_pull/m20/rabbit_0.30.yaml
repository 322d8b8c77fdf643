format: rcbf-gait-1
model:
  file: models/rabbit.yaml
  load_mass: 20
  load_position: 0.23999999999999999
  rotor_inertia: false
  femur_length: 0.40000000000000002
  tibia_length: 0.40000000000000002
phase:
  theta_plus: -0.19341082370820611
  theta_minus: 0.18567248379895868
bezier:
  degree: 5
  coefficients:
    q31: [-0.33953077280961241, -0.21769200692290941, 0.011266060700275884, 0.042983235368136759, 0.02868557124648051, 0.024459664091525203]
    q32: [0.024459664091525203, -0.073643576720593296, -0.23225877384460572, -0.91958304579350625, -0.62261929179463071, -0.33953077280961241]
    q41: [0.18099678490142956, 0.046437264993034105, 0, 0, 0, 0.21118252611348395]
    q42: [0.21118252611348395, 0.50041623162204951, 1.7999999999999974, 1.1594078827970657, 0.5422270367964267, 0.18099678490142956]
properties:
  dtheta_plus: 0.61393515273629085
  step_length: 0.29999999999999999
  step_duration: 0.99997046068024065
  speed: 0.30000886205770694
  max_abs_torque: 25.148936100968992
  min_normal_force_mg: 1.0236351954689262
  max_friction_ratio: 0.28473700408590086
  swing_clearance_mid: 0.12012536817406166
  cost_of_transport: 0.18723503638480182
  torque_cost: 640.52177251266994
  zero_dynamics_eigenvalue: 0.73748544500099522
  impact_friction_ratio: 0.11059997321255703
  liftoff_velocity: 0.31030923476832639
provenance:
  command: rcbf gait library --clearance-floor 0.06 --descent-rate 0.1 --speed-min 0.3 --friction 0.5 --torso-max 0.6 --reach-r1 0.5 --touchdown-forward 0 --contact-pull-mass 200 --step-first 0.3 --step-spacing 0.05 --step-count 8 --max-seconds 60 --height-min -0.2 --height-max 0.2 --height-spacing 0.05 --out gaits/heights_grid_pull --loads 0,5,10,15,20 (load 20 kg) (step 0.3 m, degree 5, started from rabbit_0.35.yaml)
  rcbf_version: 0.1.0
  git: 36f80cc-dirty
  date: 2026-12-22T13:43:52Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 640.514
  max_constraint_violation: 4.56894e-06
  feasible: true
  evaluations: 544
  seconds: 0.181313
  nlopt_status: 3
  settings.step_length: 0.3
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
  constraint.periodicity: 4.5204e-06
  constraint.eigenvalue: -0.162515
  constraint.phase_velocity: -0.361601
  constraint.torque_q31: -0.972412
  constraint.torque_q32: -0.986889
  constraint.torque_q41: -0.98721
  constraint.torque_q42: -0.990539
  constraint.normal_force: -0.823641
  constraint.friction+: -0.220354
  constraint.friction-: -0.558862
  constraint.torso: -0.901236
  constraint.contact_pull: 3.4598e-06
  constraint.reach: -0.4
  constraint.clearance: 4.37548e-07
  constraint.clearance_mid: -1.40251
  constraint.swing_descent: -4.86674
  constraint.touchdown_forward: 2.59916e-06
  constraint.impact_friction+: -0.606899
  constraint.impact_friction-: -0.38704
  constraint.liftoff: -0.367624
  constraint.speed_min: 4.56894e-06
