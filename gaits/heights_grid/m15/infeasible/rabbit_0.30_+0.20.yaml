format: rcbf-gait-1
model:
  file: models/rabbit.yaml
  load_mass: 15
  load_position: 0.23999999999999999
  rotor_inertia: false
  femur_length: 0.40000000000000002
  tibia_length: 0.40000000000000002
phase:
  theta_plus: -0.50201664011061597
  theta_minus: -0.02274558495302581
bezier:
  degree: 5
  coefficients:
    q31: [-1.3808220481519902, -2.0707729993640531, -0.44356391999887934, -0.2894683614385391, -0.0026441619781288057, -0.53117329313631911]
    q32: [-0.53117329313631911, -1.3478290926294303, 0.18839179534430459, -1.4999977825350888, -1.4999999999999807, -1.3808220481519902]
    q41: [1.2000012, 1.5458312528908653, 0, 0, 0, 0.45924580028383777]
    q42: [0.45924580028383777, 1.1004662778874672, 1.8, 1.8, 1.8, 1.2000012]
properties:
  dtheta_plus: 0
  step_length: 0.29999999999999993
  step_height: 0.20000000000000001
  step_duration: 479271.05515758821
  speed: 6.2595059053035765e-07
  max_abs_torque: 77.636562528943472
  min_normal_force_mg: 0.17184068772299071
  max_friction_ratio: 0.72977118572357691
  swing_clearance_mid: 0.21861436288803188
  cost_of_transport: 1.1057996178393728
  torque_cost: 3649663897.5409412
  zero_dynamics_eigenvalue: 0.43815142686177549
  impact_friction_ratio: 0.019691820033371905
  liftoff_velocity: 0
provenance:
  command: rcbf gait library --clearance-floor 0.06 --descent-rate 0.1 --speed-min 0.3 --friction 0.5 --torso-max 0.6 --reach-r1 0.5 --step-first 0.3 --step-spacing 0.05 --step-count 8 --max-seconds 60 --height-min -0.2 --height-max 0.2 --height-spacing 0.05 --out gaits/heights_grid --loads 0,5,10,15,20 (load 15 kg) (step 0.3 m, height 0.2 m, degree 5, started from rabbit_0.30_+0.10.yaml)
  rcbf_version: 0.1.0
  git: 1323ce1-dirty
  date: 2026-12-22T11:14:34Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 2.63197e+09
  max_constraint_violation: 84.1996
  feasible: false
  evaluations: 197
  seconds: 0.0459523
  nlopt_status: "stopped: nlopt roundoff-limited"
  settings.step_length: 0.3
  settings.step_height: 0.2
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
  constraint.periodicity: -1.91366
  constraint.eigenvalue: -0.461849
  constraint.phase_velocity: 84.1996
  constraint.torque_q31: -0.817809
  constraint.torque_q32: -0.938683
  constraint.torque_q41: -0.555566
  constraint.torque_q42: -0.994187
  constraint.normal_force: 0.0281593
  constraint.friction+: -0.165555
  constraint.friction-: 0.05588
  constraint.torso: -0.176906
  constraint.reach: -0.4
  constraint.clearance: 0.287245
  constraint.corner_current_back: -4.95297
  constraint.corner_target_near: -1.00133
  constraint.clearance_mid: -3.37229
  constraint.swing_descent: -22.668
  constraint.impact_friction+: -0.480215
  constraint.impact_friction-: -0.519591
  constraint.liftoff: -0.132717
  constraint.speed_min: 0.999998
