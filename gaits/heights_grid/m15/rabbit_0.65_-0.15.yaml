format: rcbf-gait-1
model:
  file: models/rabbit.yaml
  load_mass: 15
  load_position: 0.23999999999999999
  rotor_inertia: false
  femur_length: 0.40000000000000002
  tibia_length: 0.40000000000000002
phase:
  theta_plus: -0.20555834884802962
  theta_minus: 0.65691217085069997
bezier:
  degree: 5
  coefficients:
    q31: [-0.22319481061096644, 0.003317484454034153, 0.11623737107476464, 0.18778078720779601, 0.45119792393745106, 0.62477610265221017]
    q32: [0.62477610265221017, 0.47363315372159853, -0.11828294532727331, -0.83092753178194756, -0.66106115304804203, -0.22319481061096644]
    q41: [0.12766802386566387, -0.038066406925538532, 0, 9.4357220392862914e-18, 0.0077870621718909789, 0.1566672367367698]
    q42: [0.1566672367367698, 0.63828917366677596, 1.8, 1.8, 1.3377737001345935, 0.12766802386566387]
properties:
  dtheta_plus: 1.2542742170163845
  step_length: 0.64999999999999991
  step_height: -0.14999999999999999
  step_duration: 0.66259573070353872
  speed: 0.98099032317916568
  max_abs_torque: 33.868914188001895
  min_normal_force_mg: 0.19999953776920656
  max_friction_ratio: 0.50004936782759668
  swing_clearance_mid: 0.2395546432220928
  cost_of_transport: 0.18133011562862952
  torque_cost: 116.00570206019874
  zero_dynamics_eigenvalue: 0.32268221191065133
  impact_friction_ratio: 0.29936506383584105
  liftoff_velocity: 0.74102843192508738
provenance:
  command: rcbf gait library --clearance-floor 0.06 --descent-rate 0.1 --speed-min 0.3 --friction 0.5 --torso-max 0.6 --reach-r1 0.5 --step-first 0.3 --step-spacing 0.05 --step-count 8 --max-seconds 60 --height-min -0.2 --height-max 0.2 --height-spacing 0.05 --out gaits/heights_grid --loads 0,5,10,15,20 (load 15 kg) (step 0.65 m, height -0.15 m, degree 5, started from rabbit_0.65_-0.10.yaml)
  rcbf_version: 0.1.0
  git: 1323ce1-dirty
  date: 2026-12-22T11:14:50Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 116.006
  max_constraint_violation: 9.92751e-06
  feasible: true
  evaluations: 546
  seconds: 0.0877622
  nlopt_status: 3
  settings.step_length: 0.65
  settings.step_height: -0.15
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
  constraint.periodicity: 6.8539e-07
  constraint.eigenvalue: -0.577318
  constraint.phase_velocity: -20.2556
  constraint.torque_q31: -0.993018
  constraint.torque_q32: -0.994417
  constraint.torque_q41: -0.999565
  constraint.torque_q42: -0.949018
  constraint.normal_force: 2.4014e-07
  constraint.friction+: 9.92751e-06
  constraint.friction-: -0.20001
  constraint.torso: -0.915915
  constraint.reach: -0.4
  constraint.clearance: 8.42231e-07
  constraint.corner_previous_front: -0.163499
  constraint.corner_current_front: -3.69237
  constraint.clearance_mid: -3.79109
  constraint.swing_descent: -3.54379
  constraint.impact_friction+: -0.765787
  constraint.impact_friction-: -0.192207
  constraint.liftoff: -0.272403
  constraint.speed_min: -2.26997
