format: rcbf-gait-1
model:
  file: models/rabbit.yaml
  load_mass: 10
  load_position: 0.23999999999999999
  rotor_inertia: false
  femur_length: 0.40000000000000002
  tibia_length: 0.40000000000000002
phase:
  theta_plus: -0.24578674217732871
  theta_minus: 0.14466701343906541
bezier:
  degree: 5
  coefficients:
    q31: [-0.79322637850326172, -0.73320618285986761, -0.40026732440260598, 0.18556969853150601, -0.15488022579786026, -0.1831362487326558]
    q32: [-0.1831362487326558, -0.40335601273466648, -0.68397471737291127, -1.5, -1.4969399901885245, -0.79322637850326172]
    q41: [0.62673892130247943, 0.40385095678387883, 2.0753509601116301e-10, 0, 7.9871677829586115e-11, 0.18746617299405571]
    q42: [0.18746617299405571, 0.48095249299742532, 1.8000018, 1.4774455481473674, 1.8, 0.62673892130247943]
properties:
  dtheta_plus: 0.52514355102797983
  step_length: 0.29999999999999993
  step_height: 0.050000000000000003
  step_duration: 0.99997368039697521
  speed: 0.3000078960887293
  max_abs_torque: 46.00274957195149
  min_normal_force_mg: 0.75847899949341602
  max_friction_ratio: 0.20453715626702387
  swing_clearance_mid: 0.1962074523119135
  cost_of_transport: 0.52940269502643
  torque_cost: 2234.2054106255246
  zero_dynamics_eigenvalue: 0.59471039409719684
  impact_friction_ratio: 0.02235238024779769
  liftoff_velocity: 0.39289832275425041
provenance:
  command: rcbf gait library --clearance-floor 0.06 --descent-rate 0.1 --speed-min 0.3 --friction 0.5 --torso-max 0.6 --reach-r1 0.5 --touchdown-forward 0 --contact-pull-mass 200 --step-first 0.3 --step-spacing 0.05 --step-count 8 --max-seconds 60 --height-min -0.2 --height-max 0.2 --height-spacing 0.05 --out gaits/heights_grid_pull --loads 0,5,10,15,20 (load 10 kg) (step 0.3 m, height 0.05 m, degree 5, started from rabbit_0.30.yaml)
  rcbf_version: 0.1.0
  git: 36f80cc-dirty
  date: 2026-12-22T13:40:56Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 2234.18
  max_constraint_violation: 6.21651e-06
  feasible: true
  evaluations: 1394
  seconds: 0.357732
  nlopt_status: 3
  settings.step_length: 0.3
  settings.step_height: 0.05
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
  constraint.periodicity: 5.9636e-06
  constraint.eigenvalue: -0.30529
  constraint.phase_velocity: -1.34928
  constraint.torque_q31: -0.911171
  constraint.torque_q32: -0.905946
  constraint.torque_q41: -0.943958
  constraint.torque_q42: -0.963895
  constraint.normal_force: -0.558483
  constraint.friction+: -0.224104
  constraint.friction-: -0.468297
  constraint.torso: -0.525365
  constraint.contact_pull: 6.21651e-06
  constraint.reach: 3.6432e-07
  constraint.clearance: 3.74289e-07
  constraint.corner_current_back: -2.83856
  constraint.corner_target_near: -3.45756
  constraint.clearance_mid: -2.92415
  constraint.swing_descent: -22.0823
  constraint.touchdown_forward: -2.33246e-06
  constraint.impact_friction+: -0.477528
  constraint.impact_friction-: -0.522222
  constraint.liftoff: -0.496061
  constraint.speed_min: 5.06077e-06
