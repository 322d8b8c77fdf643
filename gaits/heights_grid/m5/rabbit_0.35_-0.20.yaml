format: rcbf-gait-1
model:
  file: models/rabbit.yaml
  load_mass: 5
  load_position: 0.23999999999999999
  rotor_inertia: false
  femur_length: 0.40000000000000002
  tibia_length: 0.40000000000000002
phase:
  theta_plus: -0.081080598502748735
  theta_minus: 0.44692660718993682
bezier:
  degree: 5
  coefficients:
    q31: [0.013930717773109225, 0.21006029270188187, 0.069762444714917382, 0.33064965641508803, 0.095933779951349829, 0.011980055502320036]
    q32: [0.011980055502320036, -0.14514915635460982, -0.65090355220249074, -0.24404688003772204, -0.20192497977505752, 0.013930717773109225]
    q41: [0.1400842640730503, -0.19393876238764124, 4.4431497060028549e-17, 0.36771351161836385, 0.8852978578391858, 1.2]
    q42: [1.2, 1.5553224254404434, 1.8, 1.7999999999999998, 1.037133127381741, 0.1400842640730503]
properties:
  dtheta_plus: 0.5401694257249432
  step_length: 0.35000000000000003
  step_height: -0.20000000000000001
  step_duration: 0.70584853204765841
  speed: 0.49585709130067057
  max_abs_torque: 26.491000484407273
  min_normal_force_mg: 0.19886660496487221
  max_friction_ratio: 0.22134125876594421
  swing_clearance_mid: 0.24484911943757248
  cost_of_transport: 0.39131992791117981
  torque_cost: 327.94739033444961
  zero_dynamics_eigenvalue: 0.210845807137406
  impact_friction_ratio: 0.14938771362117759
  liftoff_velocity: 0.5943824283338095
provenance:
  command: rcbf gait library --clearance-floor 0.06 --descent-rate 0.1 --speed-min 0.3 --friction 0.5 --torso-max 0.6 --reach-r1 0.5 --step-first 0.3 --step-spacing 0.05 --step-count 8 --max-seconds 60 --height-min -0.2 --height-max 0.2 --height-spacing 0.05 --out gaits/heights_grid --loads 0,5,10,15,20 (load 5 kg) (step 0.35 m, height -0.2 m, degree 5, started from rabbit_0.35_-0.15.yaml)
  rcbf_version: 0.1.0
  git: 1323ce1-dirty
  date: 2026-12-22T11:14:17Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 327.947
  max_constraint_violation: 4.78203e-06
  feasible: true
  evaluations: 867
  seconds: 0.142881
  nlopt_status: 3
  settings.step_length: 0.35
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
  constraint.periodicity: -1.82611e-06
  constraint.eigenvalue: -0.689154
  constraint.phase_velocity: -3.58115
  constraint.torque_q31: -0.993848
  constraint.torque_q32: -0.993394
  constraint.torque_q41: -0.987727
  constraint.torque_q42: -0.96881
  constraint.normal_force: 4.78203e-06
  constraint.friction+: -0.103218
  constraint.friction-: -0.0707512
  constraint.torso: -0.684158
  constraint.reach: -0.4
  constraint.clearance: -1.0475e-06
  constraint.corner_previous_front: -0.184148
  constraint.corner_current_front: -3.13883
  constraint.clearance_mid: -3.89698
  constraint.swing_descent: -9.06652
  constraint.impact_friction+: -0.642261
  constraint.impact_friction-: -0.346764
  constraint.liftoff: -0.296163
  constraint.speed_min: -0.652859
