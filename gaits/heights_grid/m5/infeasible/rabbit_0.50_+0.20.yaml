format: rcbf-gait-1
model:
  file: models/rabbit.yaml
  load_mass: 5
  load_position: 0.23999999999999999
  rotor_inertia: false
  femur_length: 0.40000000000000002
  tibia_length: 0.40000000000000002
phase:
  theta_plus: -0.54802576363663225
  theta_minus: 0.20152648671752971
bezier:
  degree: 5
  coefficients:
    q31: [-1.3220255934994201, -2.8447777735972073, -0.2683221418781529, -1.2043359725354184, 0.62643660645288579, -0.20019016243715881]
    q32: [-0.20019016243715881, -1.7530036665772313, 1.5, -1.5, -1.5, -1.3220255934994201]
    q41: [1.2000012, 1.7905827027313421, 7.0439140631428643e-13, 1.8, 5.9647359967884839e-11, 0.45543483858380135]
    q42: [0.45543483858380135, 1.2207273884479377, 1.7999999999990777, 1.7999999999928527, 1.7999999999618832, 1.2000012]
properties:
  dtheta_plus: 0
  step_length: 0.49999999999999989
  step_height: 0.20000000000000001
  step_duration: 749552.25035416114
  speed: 6.6706490409941593e-07
  max_abs_torque: 75.739275035595256
  min_normal_force_mg: 0.69880620777332214
  max_friction_ratio: 0.52607240054348092
  swing_clearance_mid: 0.23456604233372563
  cost_of_transport: 0.94818274200937702
  torque_cost: 5837514880.358201
  zero_dynamics_eigenvalue: 0.35358837341101912
  impact_friction_ratio: 0.1614349517831532
  liftoff_velocity: 0
provenance:
  command: rcbf gait library --clearance-floor 0.06 --descent-rate 0.1 --speed-min 0.3 --friction 0.5 --torso-max 0.6 --reach-r1 0.5 --step-first 0.3 --step-spacing 0.05 --step-count 8 --max-seconds 60 --height-min -0.2 --height-max 0.2 --height-spacing 0.05 --out gaits/heights_grid --loads 0,5,10,15,20 (load 5 kg) (step 0.5 m, height 0.2 m, degree 5, started from rabbit_0.50_+0.10.yaml)
  rcbf_version: 0.1.0
  git: 1323ce1-dirty
  date: 2026-12-22T11:14:22Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 18484.4
  max_constraint_violation: 0.748494
  feasible: false
  evaluations: 901
  seconds: 0.174205
  nlopt_status: 3
  settings.step_length: 0.5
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
  constraint.periodicity: -0.748494
  constraint.eigenvalue: -0.546412
  constraint.phase_velocity: 6.21196e-05
  constraint.torque_q31: 0.119029
  constraint.torque_q32: -0.561922
  constraint.torque_q41: -0.511542
  constraint.torque_q42: -0.974525
  constraint.normal_force: -0.288799
  constraint.friction+: 0.176524
  constraint.friction-: 0.000160795
  constraint.torso: 0.172506
  constraint.reach: 0.00556995
  constraint.clearance: 0.0985662
  constraint.corner_current_back: -3.84211
  constraint.corner_target_near: -2.26489
  constraint.clearance_mid: -3.69132
  constraint.swing_descent: -25.3469
  constraint.impact_friction+: -0.334238
  constraint.impact_friction-: -0.652981
  constraint.liftoff: -0.144207
  constraint.speed_min: -0.109603
