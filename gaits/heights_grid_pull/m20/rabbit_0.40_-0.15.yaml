format: rcbf-gait-1
model:
  file: models/rabbit.yaml
  load_mass: 20
  load_position: 0.23999999999999999
  rotor_inertia: false
  femur_length: 0.40000000000000002
  tibia_length: 0.40000000000000002
phase:
  theta_plus: -0.17639402466675888
  theta_minus: 0.38670503325447053
bezier:
  degree: 5
  coefficients:
    q31: [0.0091767783599571717, -0.34028494473754772, 0.27270695840163206, 0.091903430441453327, 0.26620231528281058, 0.045797103117768356]
    q32: [0.045797103117768356, -0.57397128589600865, -1.0983353100687545, -0.68293708504814976, 0.074323959250595165, 0.0091767783599571717]
    q41: [0.016164933489064285, -0.057792672045157298, 0, 0.48729579942874413, 0.72652931273766763, 1.0691223998159007]
    q42: [1.0691223998159007, 1.4986216855305905, 1.5925507929360974, 0.98000456955777038, 1.674213559807328e-20, 0.016164933489064285]
properties:
  dtheta_plus: 0.34441029172868132
  step_length: 0.39999999999999991
  step_height: -0.14999999999999999
  step_duration: 1.3333351647857967
  speed: 0.29999958792376169
  max_abs_torque: 100.0198263694711
  min_normal_force_mg: 1.2041399624743474
  max_friction_ratio: 0.19939866189679809
  swing_clearance_mid: 0.11930790134521052
  cost_of_transport: 0.61452887260944489
  torque_cost: 5266.9799897366602
  zero_dynamics_eigenvalue: 0.45910803620893148
  impact_friction_ratio: 0.1454029035667519
  liftoff_velocity: 0.37163633256878331
provenance:
  command: rcbf gait library --clearance-floor 0.06 --descent-rate 0.1 --speed-min 0.3 --friction 0.5 --torso-max 0.6 --reach-r1 0.5 --touchdown-forward 0 --contact-pull-mass 200 --step-first 0.3 --step-spacing 0.05 --step-count 8 --max-seconds 60 --height-min -0.2 --height-max 0.2 --height-spacing 0.05 --out gaits/heights_grid_pull --loads 0,5,10,15,20 (load 20 kg) (step 0.4 m, height -0.15 m, degree 5, started from rabbit_0.40_-0.10.yaml)
  rcbf_version: 0.1.0
  git: 36f80cc-dirty
  date: 2026-12-22T13:44:04Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 5266.96
  max_constraint_violation: 9.17615e-06
  feasible: true
  evaluations: 1836
  seconds: 0.295692
  nlopt_status: 3
  settings.step_length: 0.4
  settings.step_height: -0.15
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
  constraint.periodicity: -6.04819e-06
  constraint.eigenvalue: -0.440892
  constraint.phase_velocity: -0.0867687
  constraint.torque_q31: -0.902036
  constraint.torque_q32: -0.985229
  constraint.torque_q41: -0.555379
  constraint.torque_q42: -0.998442
  constraint.normal_force: -1.00414
  constraint.friction+: -0.376247
  constraint.friction-: -0.600208
  constraint.torso: -0.575667
  constraint.contact_pull: 9.17615e-06
  constraint.reach: 7.7421e-10
  constraint.clearance: -2.92546e-09
  constraint.corner_previous_front: -4.82899e-07
  constraint.corner_current_front: -2.96131
  constraint.clearance_mid: -1.38616
  constraint.swing_descent: -8.63771
  constraint.touchdown_forward: -3.28241
  constraint.impact_friction+: -0.638687
  constraint.impact_friction-: -0.350907
  constraint.liftoff: -0.340064
  constraint.speed_min: -4.27376e-05
