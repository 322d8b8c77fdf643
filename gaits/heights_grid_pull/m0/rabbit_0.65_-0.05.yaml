format: rcbf-gait-1
model:
  file: models/rabbit.yaml
  load_mass: 0
  rotor_inertia: false
  femur_length: 0.40000000000000002
  tibia_length: 0.40000000000000002
phase:
  theta_plus: -0.34230820711930043
  theta_minus: 0.49731915455809322
bezier:
  degree: 5
  coefficients:
    q31: [-0.30595010112878374, -0.90812485991443848, 0.047252989621365628, 0.54766147261047327, 0.68337373566381865, 0.56452143729041959]
    q32: [0.56452143729041959, 0.0026214594197244701, -0.32357527347632825, -0.99932395790561968, -0.14460848530446455, -0.30595010112878374]
    q41: [0.073297413219641061, 0.41246074097124252, 3.6931121885893157e-17, 0, 0, 0.011609059736021761]
    q42: [0.011609059736021761, 0.18957990624423324, 1.8, 1.7999999999999996, 3.1922155135969168e-19, 0.073297413219641061]
properties:
  dtheta_plus: 0.76380047615096336
  step_length: 0.65000000000000013
  step_height: -0.050000000000000003
  step_duration: 1.2733600535743215
  speed: 0.51046049243923608
  max_abs_torque: 44.674063424369997
  min_normal_force_mg: 0.80635208358583843
  max_friction_ratio: 0.38382651941061907
  swing_clearance_mid: 0.12782169914671671
  cost_of_transport: 0.16910284781101079
  torque_cost: 1185.7446913100009
  zero_dynamics_eigenvalue: 0.57316131202318277
  impact_friction_ratio: 0.29196783876662435
  liftoff_velocity: 0.40682948864029556
provenance:
  command: rcbf gait library --clearance-floor 0.06 --descent-rate 0.1 --speed-min 0.3 --friction 0.5 --torso-max 0.6 --reach-r1 0.5 --touchdown-forward 0 --contact-pull-mass 200 --step-first 0.3 --step-spacing 0.05 --step-count 8 --max-seconds 60 --height-min -0.2 --height-max 0.2 --height-spacing 0.05 --out gaits/heights_grid_pull --loads 0,5,10,15,20 (load 0 kg) (step 0.65 m, height -0.05 m, degree 5, started from rabbit_0.65.yaml)
  rcbf_version: 0.1.0
  git: 36f80cc-dirty
  date: 2026-12-22T13:43:47Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 1185.74
  max_constraint_violation: 2.52374e-06
  feasible: true
  evaluations: 631
  seconds: 0.153487
  nlopt_status: 3
  settings.step_length: 0.65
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
  constraint.periodicity: -2.29219e-06
  constraint.eigenvalue: -0.326839
  constraint.phase_velocity: -2.07188
  constraint.torque_q31: -0.911665
  constraint.torque_q32: -0.980475
  constraint.torque_q41: -0.973451
  constraint.torque_q42: -0.995773
  constraint.normal_force: -0.606351
  constraint.friction+: -0.0962602
  constraint.friction-: -0.310107
  constraint.torso: -0.574049
  constraint.contact_pull: 2.52374e-06
  constraint.reach: -0.4
  constraint.clearance: -0.144471
  constraint.corner_previous_front: -0.121922
  constraint.corner_current_front: -2.16546
  constraint.clearance_mid: -1.55643
  constraint.swing_descent: -5.25506
  constraint.touchdown_forward: -1.94168e-08
  constraint.impact_friction+: -0.760228
  constraint.impact_friction-: -0.199695
  constraint.liftoff: -0.299269
  constraint.speed_min: -0.701589
