format: rcbf-gait-1
model:
  file: models/rabbit.yaml
  load_mass: 10
  load_position: 0.23999999999999999
  rotor_inertia: false
  femur_length: 0.40000000000000002
  tibia_length: 0.40000000000000002
phase:
  theta_plus: -0.37947951956431136
  theta_minus: 0.26288434878430889
bezier:
  degree: 5
  coefficients:
    q31: [-1.2491584600557855, -1.9579553565092285, -0.95917210303384404, 0.75016570989239284, 0.3871663255649333, -0.16145106774000215]
    q32: [-0.16145106774000215, -0.90745923210466073, 1.5, -0.74821825194557523, -1.5, -1.2491584600557855]
    q41: [1.2000012, 1.4922298999430434, 0, 0.012655410952469321, 0, 0.3093141520656737]
    q42: [0.3093141520656737, 0.68961338948908946, 1.7999999999995664, 1.7999999999990286, 1.7999999999907688, 1.2000012]
properties:
  dtheta_plus: 0.42972930438902712
  step_length: 0.44999999999999979
  step_height: 0.14999999999999999
  step_duration: 430384.54843109712
  speed: 1.0455765701636081e-06
  max_abs_torque: 123.33848924297024
  min_normal_force_mg: 0.92144741342664027
  max_friction_ratio: 0.37606162109924707
  swing_clearance_mid: 0.37456226686449856
  cost_of_transport: 1.1083285697417216
  torque_cost: 2680058314.674468
  zero_dynamics_eigenvalue: 0.44453963227131232
  impact_friction_ratio: 0.2936354564897784
  liftoff_velocity: 0.068690101192570546
provenance:
  command: rcbf gait library --clearance-floor 0.06 --descent-rate 0.1 --speed-min 0.3 --friction 0.5 --torso-max 0.6 --reach-r1 0.5 --step-first 0.3 --step-spacing 0.05 --step-count 8 --max-seconds 60 --height-min -0.2 --height-max 0.2 --height-spacing 0.05 --out gaits/heights_grid --loads 0,5,10,15,20 (load 10 kg) (step 0.45 m, height 0.15 m, degree 5, started from rabbit_0.45_+0.10.yaml)
  rcbf_version: 0.1.0
  git: 1323ce1-dirty
  date: 2026-12-22T11:14:00Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 17940.1
  max_constraint_violation: 0.192358
  feasible: false
  evaluations: 1074
  seconds: 0.18262
  nlopt_status: 3
  settings.step_length: 0.45
  settings.step_height: 0.15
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
  constraint.periodicity: -0.192358
  constraint.eigenvalue: -0.45546
  constraint.phase_velocity: 1.60546e-05
  constraint.torque_q31: 0.013039
  constraint.torque_q32: -0.597138
  constraint.torque_q41: 3.55059e-06
  constraint.torque_q42: -0.95582
  constraint.normal_force: -0.321415
  constraint.friction+: 0.0857365
  constraint.friction-: 0.0355338
  constraint.torso: 0.0221824
  constraint.reach: 8.00988e-07
  constraint.clearance: 0.027722
  constraint.corner_current_back: -4.88661
  constraint.corner_target_near: -2.13308
  constraint.clearance_mid: -6.49125
  constraint.swing_descent: -21.2946
  constraint.impact_friction+: -0.198005
  constraint.impact_friction-: -0.761486
  constraint.liftoff: -0.128127
  constraint.speed_min: -0.0165835
