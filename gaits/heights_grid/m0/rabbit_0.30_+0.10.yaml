format: rcbf-gait-1
model:
  file: models/rabbit.yaml
  load_mass: 0
  rotor_inertia: false
  femur_length: 0.40000000000000002
  tibia_length: 0.40000000000000002
phase:
  theta_plus: -0.27601258756537383
  theta_minus: 0.14714928070347122
bezier:
  degree: 5
  coefficients:
    q31: [-1.2064794308572409, -1.9221558595206467, -0.41778625636907535, -0.50599546991722466, -0.062929615823972801, -0.52331332862150992]
    q32: [-0.52331332862150992, -1.4645446362709462, -0.11204957807535716, -1.4999999999999998, -1.5, -1.2064794308572409]
    q41: [1.0761491559942247, 1.5453471323896215, 0, 0.50365386395193057, 2.0000000000009189e-06, 0.55614068806045291]
    q42: [0.55614068806045291, 1.5371373868002518, 1.8, 0.99116704313034465, 1.8, 1.0761491559942247]
properties:
  dtheta_plus: 0.27007793853765422
  step_length: 0.30000000000000004
  step_height: 0.10000000000000001
  step_duration: 0.99998902761944564
  speed: 0.30000329175028467
  max_abs_torque: 68.249724351474541
  min_normal_force_mg: 0.32925496087252071
  max_friction_ratio: 0.18409561239849792
  swing_clearance_mid: 0.17928165527776779
  cost_of_transport: 0.84634949613176236
  torque_cost: 6961.5160001639479
  zero_dynamics_eigenvalue: 0.37567726097641319
  impact_friction_ratio: 0.20146010432751027
  liftoff_velocity: 0.13664643005762567
provenance:
  command: rcbf gait library --clearance-floor 0.06 --descent-rate 0.1 --speed-min 0.3 --friction 0.5 --torso-max 0.6 --reach-r1 0.5 --step-first 0.3 --step-spacing 0.05 --step-count 8 --max-seconds 60 --height-min -0.2 --height-max 0.2 --height-spacing 0.05 --out gaits/heights_grid --loads 0,5,10,15,20 (load 0 kg) (step 0.3 m, height 0.1 m, degree 5, started from rabbit_0.30_+0.05.yaml)
  rcbf_version: 0.1.0
  git: 1323ce1-dirty
  date: 2026-12-22T11:14:53Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 6961.47
  max_constraint_violation: 3.74305e-06
  feasible: true
  evaluations: 3263
  seconds: 0.530322
  nlopt_status: 3
  settings.step_length: 0.3
  settings.step_height: 0.1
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
  constraint.periodicity: 3.74305e-06
  constraint.eigenvalue: -0.524323
  constraint.phase_velocity: -0.823541
  constraint.torque_q31: -0.85769
  constraint.torque_q32: -0.971025
  constraint.torque_q41: -0.792978
  constraint.torque_q42: -0.996802
  constraint.normal_force: -0.129256
  constraint.friction+: -0.20003
  constraint.friction-: -0.129226
  constraint.torso: 6.5e-08
  constraint.reach: -0.134062
  constraint.clearance: 1.10608e-06
  constraint.corner_current_back: -3.24062
  constraint.corner_target_near: -2.0276
  constraint.clearance_mid: -2.58563
  constraint.swing_descent: -28.5262
  constraint.impact_friction+: -0.29266
  constraint.impact_friction-: -0.687644
  constraint.liftoff: -0.267281
  constraint.speed_min: 3.03794e-06
