format: rcbf-gait-1
model:
  file: models/rabbit.yaml
  load_mass: 10
  load_position: 0.23999999999999999
  rotor_inertia: false
  femur_length: 0.40000000000000002
  tibia_length: 0.40000000000000002
phase:
  theta_plus: -0.27902992143629629
  theta_minus: 0.58839713692153028
bezier:
  degree: 5
  coefficients:
    q31: [-0.12020805162876116, -0.77775259666566565, 0.39684567978691837, 0.66088821678802323, 0.32068065700427745, 0.21192065012590086]
    q32: [0.21192065012590086, -0.55576403293157262, -0.4729803785429732, -0.52460621111064198, -0.053602544810488595, -0.12020805162876116]
    q41: [0.019611316641063116, -0.039439414555085851, 2.5085025323526529e-06, 0.46937595679748539, 0.91470790187321382, 1.0902080298473922]
    q42: [1.0902080298473922, 1.1937322262962686, 1.7816671244862674, 1.7168733776476377, 4.3410438546782892e-21, 0.019611316641063116]
properties:
  dtheta_plus: 0.50970144147759266
  step_length: 0.60000000000000009
  step_height: -0.20000000000000001
  step_duration: 1.6590069290570488
  speed: 0.36166214226786253
  max_abs_torque: 85.267915984867372
  min_normal_force_mg: 1.0066472401494997
  max_friction_ratio: 0.49397760251549322
  swing_clearance_mid: 0.14718407680135481
  cost_of_transport: 0.43638124929056477
  torque_cost: 4413.1608673058736
  zero_dynamics_eigenvalue: 0.43455989130087919
  impact_friction_ratio: 0.2441955507242777
  liftoff_velocity: 0.32676452139612855
provenance:
  command: rcbf gait library --clearance-floor 0.06 --descent-rate 0.1 --speed-min 0.3 --friction 0.5 --torso-max 0.6 --reach-r1 0.5 --touchdown-forward 0 --contact-pull-mass 200 --step-first 0.3 --step-spacing 0.05 --step-count 8 --max-seconds 60 --height-min -0.2 --height-max 0.2 --height-spacing 0.05 --out gaits/heights_grid_pull --loads 0,5,10,15,20 (load 10 kg) (step 0.6 m, height -0.2 m, degree 5, started from rabbit_0.60_-0.15.yaml)
  rcbf_version: 0.1.0
  git: 36f80cc-dirty
  date: 2026-12-22T13:41:29Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 4413.15
  max_constraint_violation: 6.19447e-06
  feasible: true
  evaluations: 1581
  seconds: 0.389085
  nlopt_status: 3
  settings.step_length: 0.6
  settings.step_height: -0.2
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
  constraint.periodicity: -3.38774e-06
  constraint.eigenvalue: -0.46544
  constraint.phase_velocity: -0.000708213
  constraint.torque_q31: -0.845508
  constraint.torque_q32: -0.993085
  constraint.torque_q41: -0.677422
  constraint.torque_q42: -0.981349
  constraint.normal_force: -0.806663
  constraint.friction+: -0.00614026
  constraint.friction-: -0.400786
  constraint.torso: -0.358171
  constraint.contact_pull: 6.19447e-06
  constraint.reach: -0.346211
  constraint.clearance: 1.36884e-07
  constraint.corner_previous_front: 3.86752e-06
  constraint.corner_current_front: -3.1433
  constraint.clearance_mid: -1.94368
  constraint.swing_descent: -6.28648
  constraint.touchdown_forward: -1.57925
  constraint.impact_friction+: -0.722952
  constraint.impact_friction-: -0.248502
  constraint.liftoff: -0.179272
  constraint.speed_min: -0.20564
