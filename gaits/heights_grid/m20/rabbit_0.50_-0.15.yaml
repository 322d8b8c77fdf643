format: rcbf-gait-1
model:
  file: models/rabbit.yaml
  load_mass: 20
  load_position: 0.23999999999999999
  rotor_inertia: false
  femur_length: 0.40000000000000002
  tibia_length: 0.40000000000000002
phase:
  theta_plus: -0.13812795773325925
  theta_minus: 0.54650531873247887
bezier:
  degree: 5
  coefficients:
    q31: [-0.10070737781132312, 0.11632183470601894, -0.04939377137993585, 0.29260833542263764, 0.24788857580058921, 0.28579638476042524]
    q32: [0.28579638476042524, 0.16510765000290581, -0.68619682290051753, -0.5954974756921515, -0.43539368851081844, -0.10070737781132312]
    q41: [0.11125131624336194, -0.083146023914535391, 1.2442487831714085e-16, 0.032020505851264695, 0.44519513086217927, 0.7075103440313415]
    q42: [0.7075103440313415, 1.1091205865614033, 1.8, 1.8, 1.1427080159936711, 0.11125131624336194]
properties:
  dtheta_plus: 0.97862561655876823
  step_length: 0.5
  step_height: -0.14999999999999999
  step_duration: 0.63022538361064884
  speed: 0.7933669652203319
  max_abs_torque: 29.812754889405113
  min_normal_force_mg: 0.19328406469035905
  max_friction_ratio: 0.32315566301296722
  swing_clearance_mid: 0.23010581089811724
  cost_of_transport: 0.23789557927786467
  torque_cost: 173.45367169348842
  zero_dynamics_eigenvalue: 0.30247343078585409
  impact_friction_ratio: 0.20733480052162828
  liftoff_velocity: 0.74902147785531192
provenance:
  command: rcbf gait library --clearance-floor 0.06 --descent-rate 0.1 --speed-min 0.3 --friction 0.5 --torso-max 0.6 --step-first 0.35 --step-spacing 0.05 --step-count 7 --max-seconds 60 --height-min -0.2 --height-max 0.2 --height-spacing 0.05 --out gaits/heights_grid/m20 (step 0.5 m, height -0.15 m, degree 5, started from rabbit_0.50_-0.10.yaml)
  rcbf_version: 0.1.0
  git: 5f7d850-dirty
  date: 2026-12-22T10:33:49Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 173.453
  max_constraint_violation: 6.8934e-06
  feasible: true
  evaluations: 631
  seconds: 0.102833
  nlopt_status: 3
  settings.step_length: 0.5
  settings.step_height: -0.15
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
  constraint.periodicity: -6.8934e-06
  constraint.eigenvalue: -0.597527
  constraint.phase_velocity: -11.5457
  constraint.torque_q31: -0.996945
  constraint.torque_q32: -0.986702
  constraint.torque_q41: -0.972644
  constraint.torque_q42: -0.960498
  constraint.normal_force: 5.18691e-06
  constraint.friction+: -0.0687885
  constraint.friction-: -0.124754
  constraint.torso: -0.844923
  constraint.clearance: -4.54523e-08
  constraint.corner_previous_front: -0.0634711
  constraint.corner_current_front: -3.73937
  constraint.clearance_mid: -3.60212
  constraint.swing_descent: -5.11514
  constraint.impact_friction+: -0.692605
  constraint.impact_friction-: -0.286571
  constraint.liftoff: -0.312904
  constraint.speed_min: -1.64457
