format: rcbf-gait-1
model:
  file: models/rabbit.yaml
  load_mass: 20
  load_position: 0.23999999999999999
  rotor_inertia: false
  femur_length: 0.40000000000000002
  tibia_length: 0.40000000000000002
phase:
  theta_plus: -0.29513218143255343
  theta_minus: 0.18534789308176705
bezier:
  degree: 5
  coefficients:
    q31: [-1.1089393392260483, -1.7492032844542176, -0.60599101514010745, -0.1129155107118171, 0.13673859829643933, -0.3120802596691663]
    q32: [-0.3120802596691663, -1.092746921380185, 1.5, -1.4995923999725158, -1.4999970000014999, -1.1089393392260483]
    q41: [0.98776929012042869, 1.2111082302455383, 0, 0, 0, 0.35501128003530558]
    q42: [0.35501128003530558, 0.86725718405021102, 1.8, 1.8, 1.8, 0.98776929012042869]
properties:
  dtheta_plus: 0.31647357275137611
  step_length: 0.34999999999999998
  step_height: 0.10000000000000001
  step_duration: 1.1666663131554629
  speed: 0.30000009090290852
  max_abs_torque: 107.37543752459452
  min_normal_force_mg: 1.2206975079071345
  max_friction_ratio: 0.2578600556408206
  swing_clearance_mid: 0.36107998004236386
  cost_of_transport: 1.0847853889784216
  torque_cost: 13463.024593406317
  zero_dynamics_eigenvalue: 0.53513074379887415
  impact_friction_ratio: 0.24474729464030065
  liftoff_velocity: 0.09637261494156571
provenance:
  command: rcbf gait library --clearance-floor 0.06 --descent-rate 0.1 --speed-min 0.3 --friction 0.5 --torso-max 0.6 --reach-r1 0.5 --touchdown-forward 0 --contact-pull-mass 200 --step-first 0.3 --step-spacing 0.05 --step-count 8 --max-seconds 60 --height-min -0.2 --height-max 0.2 --height-spacing 0.05 --out gaits/heights_grid_pull --loads 0,5,10,15,20 (load 20 kg) (step 0.35 m, height 0.1 m, degree 5, started from rabbit_0.35_+0.05.yaml)
  rcbf_version: 0.1.0
  git: 36f80cc-dirty
  date: 2026-12-22T13:43:59Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 13463
  max_constraint_violation: 2.3815e-06
  feasible: true
  evaluations: 3358
  seconds: 0.560033
  nlopt_status: 3
  settings.step_length: 0.35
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
  constraint.periodicity: 3.77163e-07
  constraint.eigenvalue: -0.364869
  constraint.phase_velocity: -1.50389
  constraint.torque_q31: -0.780526
  constraint.torque_q32: -0.89844
  constraint.torque_q41: -0.487579
  constraint.torque_q42: -0.984414
  constraint.normal_force: -1.0207
  constraint.friction+: -0.521685
  constraint.friction-: -0.464383
  constraint.torso: -2.89482e-07
  constraint.contact_pull: -0.764469
  constraint.reach: -0.049978
  constraint.clearance: 3.44493e-07
  constraint.corner_current_back: -4.76706
  constraint.corner_target_near: -2.13351
  constraint.clearance_mid: -6.2216
  constraint.swing_descent: -25.8625
  constraint.touchdown_forward: -12.7909
  constraint.impact_friction+: -0.247935
  constraint.impact_friction-: -0.723396
  constraint.liftoff: -0.207462
  constraint.speed_min: 2.3815e-06
