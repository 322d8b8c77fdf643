format: rcbf-gait-1
model:
  file: models/rabbit.yaml
  load_mass: 15
  load_position: 0.23999999999999999
  rotor_inertia: false
  femur_length: 0.40000000000000002
  tibia_length: 0.40000000000000002
phase:
  theta_plus: -0.14163676407106315
  theta_minus: 0.31029561715163967
bezier:
  degree: 5
  coefficients:
    q31: [-0.16386641935492161, 0.051032082531123596, 0.075347045585068009, 0.035355979088032403, 0.13556098152689947, 0.11728832382343995]
    q32: [0.11728832382343995, -0.008204775800220776, -0.41700332737339274, -0.89146871015425755, -0.46685567417612511, -0.16386641935492161]
    q41: [0.1363521687553963, -0.074682963142397918, 0, 0, 0.17314414617189322, 0.47790744484407877]
    q42: [0.47790744484407877, 0.91298282796577568, 1.8, 1.8, 0.92165501436099628, 0.1363521687553963]
properties:
  dtheta_plus: 0.87270292495539981
  step_length: 0.34999999999999992
  step_height: -0.050000000000000003
  step_duration: 0.59112633896418199
  speed: 0.59209001008701023
  max_abs_torque: 15.307422077919426
  min_normal_force_mg: 0.19999827295079661
  max_friction_ratio: 0.38111944965052219
  swing_clearance_mid: 0.20986900123983621
  cost_of_transport: 0.15171487540663395
  torque_cost: 69.872720163816425
  zero_dynamics_eigenvalue: 0.47739091482199741
  impact_friction_ratio: 0.22391382016379013
  liftoff_velocity: 0.69939839778707358
provenance:
  command: rcbf gait library --clearance-floor 0.06 --descent-rate 0.1 --speed-min 0.3 --friction 0.5 --torso-max 0.6 --reach-r1 0.5 --step-first 0.3 --step-spacing 0.05 --step-count 8 --max-seconds 60 --height-min -0.2 --height-max 0.2 --height-spacing 0.05 --out gaits/heights_grid --loads 0,5,10,15,20 (load 15 kg) (step 0.35 m, height -0.05 m, degree 5, started from rabbit_0.35.yaml)
  rcbf_version: 0.1.0
  git: 1323ce1-dirty
  date: 2026-12-22T11:14:37Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 69.8724
  max_constraint_violation: 6.29649e-06
  feasible: true
  evaluations: 884
  seconds: 0.14243
  nlopt_status: 3
  settings.step_length: 0.35
  settings.step_height: -0.05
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
  constraint.periodicity: -5.42883e-06
  constraint.eigenvalue: -0.422609
  constraint.phase_velocity: -6.81691
  constraint.torque_q31: -0.999289
  constraint.torque_q32: -0.989586
  constraint.torque_q41: -0.998796
  constraint.torque_q42: -0.996013
  constraint.normal_force: 6.29649e-06
  constraint.friction+: -0.023775
  constraint.friction-: -0.176219
  constraint.torso: -0.916185
  constraint.reach: -0.4
  constraint.clearance: -1.52537e-08
  constraint.corner_previous_front: -0.513863
  constraint.corner_current_front: -2.93241
  constraint.clearance_mid: -3.19738
  constraint.swing_descent: -5.0942
  constraint.impact_friction+: -0.706421
  constraint.impact_friction-: -0.269415
  constraint.liftoff: -0.463379
  constraint.speed_min: -0.973646
