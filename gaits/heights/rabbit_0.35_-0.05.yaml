format: rcbf-gait-1
model:
  file: models/rabbit.yaml
  load_mass: 0
  rotor_inertia: false
  femur_length: 0.40000000000000002
  tibia_length: 0.40000000000000002
phase:
  theta_plus: -0.14157695554359678
  theta_minus: 0.31076782917257867
bezier:
  degree: 5
  coefficients:
    q31: [-0.14514001471444882, 0.065448506458317651, 0.1289357805343766, 0.13126472187681479, 0.18020815977917481, 0.14550639271816332]
    q32: [0.14550639271816332, 0.034580889493126085, -0.33713838983896866, -0.76505533577542084, -0.39532739036257658, -0.14514001471444882]
    q41: [0.16128868431600724, -0.048864593728247585, 0, 1.1032303714038905e-18, 0.18555889214767862, 0.48468543888313381]
    q42: [0.48468543888313381, 0.88110464899067265, 1.8, 1.8, 0.87081751300408161, 0.16128868431600724]
properties:
  dtheta_plus: 0.89093202189979626
  step_length: 0.34999999999999992
  step_height: -0.050000000000000003
  step_duration: 0.58380208321266991
  speed: 0.59951824439191048
  max_abs_torque: 11.365737583840936
  min_normal_force_mg: 0.19999741988176306
  max_friction_ratio: 0.51590671618924788
  swing_clearance_mid: 0.20928728287785953
  cost_of_transport: 0.1159369836476863
  torque_cost: 49.734459973012378
  zero_dynamics_eigenvalue: 0.46602565069667856
  impact_friction_ratio: 0.27212581277405729
  liftoff_velocity: 0.6920065699136404
provenance:
  command: rcbf gait library --clearance-floor 0.06 --descent-rate 0.1 --step-first 0.3 --step-spacing 0.05 --step-count 8 --max-seconds 60 --height-min -0.2 --height-max 0.2 --height-spacing 0.05 --out gaits/heights (step 0.35 m, height -0.05 m, degree 5, started from rabbit_0.35.yaml)
  rcbf_version: 0.1.0
  git: 90ac1b8-dirty
  date: 2026-12-22T07:15:50Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 49.7341
  max_constraint_violation: 8.78004e-06
  feasible: true
  evaluations: 919
  seconds: 0.142886
  nlopt_status: 3
  settings.step_length: 0.35
  settings.step_height: -0.05
  settings.stone_width: 0.05
  settings.corner_clearance: 0.02
  settings.speed: free
  settings.degree: 5
  settings.torque_limit: 150
  settings.min_normal_fraction: 0.2
  settings.friction: 0.6
  settings.clearance_mid: 0.05
  settings.clearance_floor: 0.06
  settings.max_eigenvalue: 0.9
  settings.samples: 26
  settings.steps: 100
  settings.final_steps: 400
  settings.final_samples: 201
  constraint.periodicity: -8.78004e-06
  constraint.eigenvalue: -0.433974
  constraint.phase_velocity: -7.42152
  constraint.torque_q31: -0.999378
  constraint.torque_q32: -0.994259
  constraint.torque_q41: -0.999256
  constraint.torque_q42: -0.997559
  constraint.normal_force: 6.82993e-06
  constraint.friction+: -0.0168171
  constraint.friction-: -0.223175
  constraint.clearance: -5.55462e-07
  constraint.corner_previous_front: -0.57171
  constraint.corner_current_front: -2.77059
  constraint.clearance_mid: -3.18575
  constraint.swing_descent: -5.29453
  constraint.impact_friction+: -0.841524
  constraint.impact_friction-: -0.316369
  constraint.liftoff: -0.471963
