format: rcbf-gait-1
model:
  file: models/rabbit.yaml
  load_mass: 20
  load_position: 0.23999999999999999
  rotor_inertia: false
  femur_length: 0.40000000000000002
  tibia_length: 0.40000000000000002
phase:
  theta_plus: -0.17546012053447813
  theta_minus: 0.6264847523810283
bezier:
  degree: 5
  coefficients:
    q31: [-0.16239046195902346, 0.068874019271634279, 0.076088465201436209, 0.21247729908366891, 0.380248574484088, 0.5073889309607128]
    q32: [0.5073889309607128, 0.37887405060197088, -0.28271748964008958, -0.79311377653113524, -0.57360133894551302, -0.16239046195902346]
    q41: [0.11598558862729823, -0.058940754895858302, 0, 0, 0.18472794787031385, 0.38031654861883857]
    q42: [0.38031654861883857, 0.82332833834199393, 1.8, 1.7999999999999996, 1.2858964223410971, 0.11598558862729823]
properties:
  dtheta_plus: 1.2022416675182539
  step_length: 0.60000000000000009
  step_height: -0.14999999999999999
  step_duration: 0.62565043028360934
  speed: 0.95900197771464513
  max_abs_torque: 37.092127453818975
  min_normal_force_mg: 0.1932851240051294
  max_friction_ratio: 0.4100346677170848
  swing_clearance_mid: 0.23679049968671689
  cost_of_transport: 0.20202470298553321
  torque_cost: 127.71440027040603
  zero_dynamics_eigenvalue: 0.32181876295264955
  impact_friction_ratio: 0.25737287044595375
  liftoff_velocity: 0.77924398199774525
provenance:
  command: rcbf gait library --clearance-floor 0.06 --descent-rate 0.1 --speed-min 0.3 --friction 0.5 --torso-max 0.6 --reach-r1 0.5 --step-first 0.3 --step-spacing 0.05 --step-count 8 --max-seconds 60 --height-min -0.2 --height-max 0.2 --height-spacing 0.05 --out gaits/heights_grid --loads 0,5,10,15,20 (load 20 kg) (step 0.6 m, height -0.15 m, degree 5, started from rabbit_0.60_-0.10.yaml)
  rcbf_version: 0.1.0
  git: 1323ce1-dirty
  date: 2026-12-22T11:15:29Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 127.714
  max_constraint_violation: 9.2308e-06
  feasible: true
  evaluations: 579
  seconds: 0.0935999
  nlopt_status: 3
  settings.step_length: 0.6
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
  constraint.periodicity: -7.11438e-06
  constraint.eigenvalue: -0.578181
  constraint.phase_velocity: -19.1995
  constraint.torque_q31: -0.995919
  constraint.torque_q32: -0.993394
  constraint.torque_q41: -0.997189
  constraint.torque_q42: -0.938852
  constraint.normal_force: 9.2308e-06
  constraint.friction+: -0.0276695
  constraint.friction-: -0.154009
  constraint.torso: -0.881563
  constraint.reach: -0.4
  constraint.clearance: -3.47756e-07
  constraint.corner_previous_front: -0.11289
  constraint.corner_current_front: -3.74487
  constraint.clearance_mid: -3.73581
  constraint.swing_descent: -3.94661
  constraint.impact_friction+: -0.73347
  constraint.impact_friction-: -0.23497
  constraint.liftoff: -0.292529
  constraint.speed_min: -2.19669
