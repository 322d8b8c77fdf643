format: rcbf-gait-1
model:
  file: models/rabbit.yaml
  load_mass: 20
  load_position: 0.23999999999999999
  rotor_inertia: false
  femur_length: 0.40000000000000002
  tibia_length: 0.40000000000000002
phase:
  theta_plus: -0.091337760373309262
  theta_minus: 0.50232478440296813
bezier:
  degree: 5
  coefficients:
    q31: [-0.021175147531770008, 0.16532626264776101, -0.07522903068239209, 0.33889153046440923, 0.13006925331323516, 0.069941524587315659]
    q32: [0.069941524587315659, -0.11034033053835433, -0.88542354778254762, -0.30103442847725853, -0.27899139804298451, -0.021175147531770008]
    q41: [0.10708939433342224, -0.17775653831113186, 2.9154357883790785e-17, 0.26969887489264777, 0.79499128738674274, 1.1121811396478056]
    q42: [1.1121811396478056, 1.5244914344498866, 1.8, 1.8, 1.1084377643064114, 0.10708939433342224]
properties:
  dtheta_plus: 0.60554749583100786
  step_length: 0.40000000000000008
  step_height: -0.20000000000000001
  step_duration: 0.70465416437297002
  speed: 0.5676543476556849
  max_abs_torque: 32.356332393571563
  min_normal_force_mg: 0.19978843161182747
  max_friction_ratio: 0.28449155978275087
  swing_clearance_mid: 0.24307837064448756
  cost_of_transport: 0.39226728815357681
  torque_cost: 354.93254083472937
  zero_dynamics_eigenvalue: 0.21851533127379028
  impact_friction_ratio: 0.14345227040741071
  liftoff_velocity: 0.6319719024980579
provenance:
  command: rcbf gait library --clearance-floor 0.06 --descent-rate 0.1 --speed-min 0.3 --friction 0.5 --torso-max 0.6 --reach-r1 0.5 --step-first 0.3 --step-spacing 0.05 --step-count 8 --max-seconds 60 --height-min -0.2 --height-max 0.2 --height-spacing 0.05 --out gaits/heights_grid --loads 0,5,10,15,20 (load 20 kg) (step 0.4 m, height -0.2 m, degree 5, started from rabbit_0.40_-0.15.yaml)
  rcbf_version: 0.1.0
  git: 1323ce1-dirty
  date: 2026-12-22T11:15:21Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 354.932
  max_constraint_violation: 7.6031e-06
  feasible: true
  evaluations: 766
  seconds: 0.124914
  nlopt_status: 3
  settings.step_length: 0.4
  settings.step_height: -0.2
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
  constraint.periodicity: -2.71915e-06
  constraint.eigenvalue: -0.681485
  constraint.phase_velocity: -4.38988
  constraint.torque_q31: -0.991456
  constraint.torque_q32: -0.989874
  constraint.torque_q41: -0.98677
  constraint.torque_q42: -0.95347
  constraint.normal_force: 7.6031e-06
  constraint.friction+: -0.107632
  constraint.friction-: -0.0431003
  constraint.torso: -0.775547
  constraint.reach: -0.4
  constraint.clearance: -1.1876e-06
  constraint.corner_previous_front: -0.107079
  constraint.corner_current_front: -3.77045
  constraint.clearance_mid: -3.86157
  constraint.swing_descent: -7.64719
  constraint.impact_friction+: -0.636932
  constraint.impact_friction-: -0.352935
  constraint.liftoff: -0.286162
  constraint.speed_min: -0.892185
