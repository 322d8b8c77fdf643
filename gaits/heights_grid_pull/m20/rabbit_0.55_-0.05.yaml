format: rcbf-gait-1
model:
  file: models/rabbit.yaml
  load_mass: 20
  load_position: 0.23999999999999999
  rotor_inertia: false
  femur_length: 0.40000000000000002
  tibia_length: 0.40000000000000002
phase:
  theta_plus: -0.2619548383288165
  theta_minus: 0.44293133062814483
bezier:
  degree: 5
  coefficients:
    q31: [-0.14961923295013402, 0.003923327486494238, 0.011300690963132951, 0.061143259394373158, 0.35256039199141037, 0.54269277574537167]
    q32: [0.54269277574537167, 0.60265113331719011, -0.30405747472578221, -1.2971492896648924, -0.3430813654301797, -0.14961923295013402]
    q41: [0.0075071982497551884, 0.013314083786936021, 0, 0, 0, 0.032655518772666495]
    q42: [0.032655518772666495, 0.17041436922040942, 1.3226859601479832, 1.6227430896863586, 2.440465081919157e-14, 0.0075071982497551884]
properties:
  dtheta_plus: 1.0697436884100295
  step_length: 0.54999999999999982
  step_height: -0.050000000000000003
  step_duration: 1.2673696830722385
  speed: 0.43396966752963628
  max_abs_torque: 40.930233070197396
  min_normal_force_mg: 1.1551026468167969
  max_friction_ratio: 0.41636942201315186
  swing_clearance_mid: 0.08520557458715794
  cost_of_transport: 0.21446372909588329
  torque_cost: 751.70325179423014
  zero_dynamics_eigenvalue: 0.53108055011600008
  impact_friction_ratio: 0.25070960458093539
  liftoff_velocity: 0.52264353119277207
provenance:
  command: rcbf gait library --clearance-floor 0.06 --descent-rate 0.1 --speed-min 0.3 --friction 0.5 --torso-max 0.6 --reach-r1 0.5 --touchdown-forward 0 --contact-pull-mass 200 --step-first 0.3 --step-spacing 0.05 --step-count 8 --max-seconds 60 --height-min -0.2 --height-max 0.2 --height-spacing 0.05 --out gaits/heights_grid_pull --loads 0,5,10,15,20 (load 20 kg) (step 0.55 m, height -0.05 m, degree 5, started from rabbit_0.55.yaml)
  rcbf_version: 0.1.0
  git: 36f80cc-dirty
  date: 2026-12-22T13:44:14Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 751.703
  max_constraint_violation: 4.15964e-06
  feasible: true
  evaluations: 851
  seconds: 0.150718
  nlopt_status: 3
  settings.step_length: 0.55
  settings.step_height: -0.05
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
  constraint.periodicity: 4.12135e-07
  constraint.eigenvalue: -0.368919
  constraint.phase_velocity: -0.517262
  constraint.torque_q31: -0.925543
  constraint.torque_q32: -0.952254
  constraint.torque_q41: -0.977613
  constraint.torque_q42: -0.985452
  constraint.normal_force: -0.957114
  constraint.friction+: -0.105335
  constraint.friction-: -0.438627
  constraint.torso: -0.805296
  constraint.contact_pull: 4.15964e-06
  constraint.reach: -0.4
  constraint.clearance: -0.0282566
  constraint.corner_previous_front: 1.06042e-07
  constraint.corner_current_front: -1.32576
  constraint.clearance_mid: -0.704111
  constraint.swing_descent: -4.37704
  constraint.touchdown_forward: -3.85605e-09
  constraint.impact_friction+: -0.728174
  constraint.impact_friction-: -0.241807
  constraint.liftoff: -0.31783
  constraint.speed_min: -0.446561
