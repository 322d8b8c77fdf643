format: rcbf-gait-1
model:
  file: models/rabbit.yaml
  load_mass: 15
  load_position: 0.23999999999999999
  rotor_inertia: false
  femur_length: 0.40000000000000002
  tibia_length: 0.40000000000000002
phase:
  theta_plus: -0.37150626918451551
  theta_minus: 0.27879830580313464
bezier:
  degree: 5
  coefficients:
    q31: [-0.99104860849762177, -1.1695222643981911, -0.58191302723523719, 0.53041472738096962, -0.17048780040741687, -0.10708644074053603]
    q32: [-0.10708644074053603, -0.29480870691911554, -0.20135033237506436, -1.2146224387141613, -1.499999999999994, -0.99104860849762177]
    q41: [0.53786519131984611, 0.71905083673054326, 0, 1.3378807848607738e-14, 1.7479321598014098e-15, 0.070550005780974895]
    q42: [0.070550005780974895, 0.24788902966263407, 1.8, 1.8, 1.2631955974427154, 0.53786519131984611]
properties:
  dtheta_plus: 0.77330434338262199
  step_length: 0.5
  step_height: 0.050000000000000003
  step_duration: 1.3169890891329794
  speed: 0.37965386663086764
  max_abs_torque: 65.772054944136158
  min_normal_force_mg: 0.95968658962919273
  max_friction_ratio: 0.47026953848520753
  swing_clearance_mid: 0.18245231274092227
  cost_of_transport: 0.34400847546933416
  torque_cost: 2613.6023157838667
  zero_dynamics_eigenvalue: 0.53841458929198349
  impact_friction_ratio: 0.11764175076060265
  liftoff_velocity: 0.2796538413220292
provenance:
  command: rcbf gait library --clearance-floor 0.06 --descent-rate 0.1 --speed-min 0.3 --friction 0.5 --torso-max 0.6 --reach-r1 0.5 --touchdown-forward 0 --contact-pull-mass 200 --step-first 0.3 --step-spacing 0.05 --step-count 8 --max-seconds 60 --height-min -0.2 --height-max 0.2 --height-spacing 0.05 --out gaits/heights_grid_pull --loads 0,5,10,15,20 (load 15 kg) (step 0.5 m, height 0.05 m, degree 5, started from rabbit_0.50.yaml)
  rcbf_version: 0.1.0
  git: 36f80cc-dirty
  date: 2026-12-22T13:42:50Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 2613.6
  max_constraint_violation: 2.29752e-06
  feasible: true
  evaluations: 1023
  seconds: 0.256171
  nlopt_status: 3
  settings.step_length: 0.5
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
  constraint.periodicity: -2.29752e-06
  constraint.eigenvalue: -0.361585
  constraint.phase_velocity: -1.02056
  constraint.torque_q31: -0.810933
  constraint.torque_q32: -0.936631
  constraint.torque_q41: -0.902386
  constraint.torque_q42: -0.986293
  constraint.normal_force: -0.759686
  constraint.friction+: -0.0285312
  constraint.friction-: -0.336131
  constraint.torso: -0.282331
  constraint.contact_pull: -0.187442
  constraint.reach: -0.4
  constraint.clearance: 1.55595e-09
  constraint.corner_current_back: -3.37553
  constraint.corner_target_near: -1.49098
  constraint.clearance_mid: -2.64905
  constraint.swing_descent: -10.6212
  constraint.touchdown_forward: 6.91512e-08
  constraint.impact_friction+: -0.613412
  constraint.impact_friction-: -0.37974
  constraint.liftoff: -0.23015
  constraint.speed_min: -0.265543
