format: rcbf-gait-1
model:
  file: models/rabbit.yaml
  load_mass: 5
  load_position: 0.23999999999999999
  rotor_inertia: false
  femur_length: 0.40000000000000002
  tibia_length: 0.40000000000000002
phase:
  theta_plus: -0.12197885714791395
  theta_minus: 0.26700336002877251
bezier:
  degree: 5
  coefficients:
    q31: [-0.14603748971290301, 0.050741157282319843, 0.083592207300061463, 0.068571863284674101, 0.092669376106363513, 0.038439203850617137]
    q32: [0.038439203850617137, -0.092903718375725364, -0.4670873247121417, -0.77262489589894945, -0.39531565132760765, -0.14603748971290301]
    q41: [0.14847162310720799, -0.060346168313585663, 2.1374439807293237e-18, 3.3386023899325028e-18, 0.24049459976054507, 0.5574826703335406]
    q42: [0.5574826703335406, 0.97351958352525658, 1.8, 1.6732002430741171, 0.82352239077153866, 0.14847162310720799]
properties:
  dtheta_plus: 0.76633814872928174
  step_length: 0.29999999999999999
  step_height: -0.050000000000000003
  step_duration: 0.56533329022474255
  speed: 0.53066041782315354
  max_abs_torque: 12.772687875255468
  min_normal_force_mg: 0.19955701901331044
  max_friction_ratio: 0.33439127934982127
  swing_clearance_mid: 0.19598520928516538
  cost_of_transport: 0.13343229028060608
  torque_cost: 54.714302559076735
  zero_dynamics_eigenvalue: 0.46575177029941967
  impact_friction_ratio: 0.21290189641642357
  liftoff_velocity: 0.69415862912083659
provenance:
  command: rcbf gait library --clearance-floor 0.06 --descent-rate 0.1 --speed-min 0.3 --friction 0.5 --torso-max 0.6 --reach-r1 0.5 --step-first 0.3 --step-spacing 0.05 --step-count 8 --max-seconds 60 --height-min -0.2 --height-max 0.2 --height-spacing 0.05 --out gaits/heights_grid --loads 0,5,10,15,20 (load 5 kg) (step 0.3 m, height -0.05 m, degree 5, started from rabbit_0.30.yaml)
  rcbf_version: 0.1.0
  git: 1323ce1-dirty
  date: 2026-12-22T11:14:13Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 54.714
  max_constraint_violation: 8.95885e-06
  feasible: true
  evaluations: 1343
  seconds: 0.219909
  nlopt_status: 3
  settings.step_length: 0.3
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
  constraint.periodicity: -6.65103e-06
  constraint.eigenvalue: -0.434248
  constraint.phase_velocity: -5.61206
  constraint.torque_q31: -0.999251
  constraint.torque_q32: -0.992749
  constraint.torque_q41: -0.999203
  constraint.torque_q42: -0.997521
  constraint.normal_force: 8.95885e-06
  constraint.friction+: -0.03312
  constraint.friction-: -0.166871
  constraint.torso: -0.909779
  constraint.reach: -0.4
  constraint.clearance: -3.89132e-07
  constraint.corner_previous_front: -0.585861
  constraint.corner_current_front: -2.49634
  constraint.clearance_mid: -2.9197
  constraint.swing_descent: -6.47852
  constraint.impact_friction+: -0.697274
  constraint.impact_friction-: -0.280805
  constraint.liftoff: -0.527511
  constraint.speed_min: -0.768882
