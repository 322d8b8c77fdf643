format: rcbf-gait-1
model:
  file: models/rabbit.yaml
  load_mass: 20
  load_position: 0.23999999999999999
  rotor_inertia: false
  femur_length: 0.40000000000000002
  tibia_length: 0.40000000000000002
phase:
  theta_plus: -0.51179814930501766
  theta_minus: 0.41900340961455518
bezier:
  degree: 5
  coefficients:
    q31: [-1.4636948744703187, -2.1691704958743867, -0.46687325710409133, -0.091265024767476777, -0.16024578332600922, -0.010123706119503306]
    q32: [-0.010123706119503306, 0.077523567199204321, 1.4999999999687172, -1.3213592989897094, -1.4999999999727063, -1.4636948744703187]
    q41: [1.1825362524772796, 1.6187078294528978, 0, 0, 1.1264085119259359, 0.13699703361479468]
    q42: [0.13699703361479468, -1.0023394608858751, 1.8, 1.8, 1.8, 1.1825362524772796]
properties:
  dtheta_plus: 0.76539698380381027
  step_length: 0.65000000000000013
  step_height: 0.14999999999999999
  step_duration: 404899.59763406281
  speed: 1.6053362458202597e-06
  max_abs_torque: 148.47771825319685
  min_normal_force_mg: 0.67673010597639283
  max_friction_ratio: 0.42012002870188736
  swing_clearance_mid: 0.30346749392329986
  cost_of_transport: 0.84824195512892608
  torque_cost: 1593442259.4039676
  zero_dynamics_eigenvalue: 0.44137656504599498
  impact_friction_ratio: 0.057227950901081188
  liftoff_velocity: 0.038907535975437502
provenance:
  command: rcbf gait library --clearance-floor 0.06 --descent-rate 0.1 --speed-min 0.3 --friction 0.5 --torso-max 0.6 --step-first 0.35 --step-spacing 0.05 --step-count 7 --max-seconds 60 --height-min -0.2 --height-max 0.2 --height-spacing 0.05 --out gaits/heights_grid/m20 (step 0.65 m, height 0.15 m, degree 5, started from rabbit_0.60_+0.15.yaml)
  rcbf_version: 0.1.0
  git: 5f7d850-dirty
  date: 2026-12-22T10:33:54Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 1.30396e+09
  max_constraint_violation: 13.7488
  feasible: false
  evaluations: 573
  seconds: 0.108693
  nlopt_status: 3
  settings.step_length: 0.65
  settings.step_height: 0.15
  settings.stone_width: 0.05
  settings.corner_clearance: 0.02
  settings.speed: free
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
  constraint.periodicity: -0.0320409
  constraint.eigenvalue: -0.458623
  constraint.phase_velocity: 13.7488
  constraint.torque_q31: -0.640993
  constraint.torque_q32: -0.822755
  constraint.torque_q41: 0.0126878
  constraint.torque_q42: -0.962589
  constraint.normal_force: -0.456844
  constraint.friction+: -0.376318
  constraint.friction-: -0.17687
  constraint.torso: 0.0266042
  constraint.clearance: 6.52562e-08
  constraint.corner_current_back: -4.00631
  constraint.corner_target_near: -0.453898
  constraint.clearance_mid: -5.06935
  constraint.swing_descent: -11.8794
  constraint.impact_friction+: -0.556318
  constraint.impact_friction-: -0.442049
  constraint.liftoff: -0.0434151
  constraint.speed_min: 0.999994
