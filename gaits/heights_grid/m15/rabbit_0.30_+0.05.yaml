format: rcbf-gait-1
model:
  file: models/rabbit.yaml
  load_mass: 15
  load_position: 0.23999999999999999
  rotor_inertia: false
  femur_length: 0.40000000000000002
  tibia_length: 0.40000000000000002
phase:
  theta_plus: -0.2516789743813399
  theta_minus: 0.13978785771672869
bezier:
  degree: 5
  coefficients:
    q31: [-0.84649010621744158, -0.82248290830059445, -0.35892728272158997, 0.10445186254080423, -0.22932185505746155, -0.25996438173388875]
    q32: [-0.25996438173388875, -0.50301820483192095, -0.55061912133838331, -1.5, -1.4999970000009279, -0.84649010621744158]
    q41: [0.63232285170057778, 0.52289787672679378, 0, 0, 0, 0.24220506692960941]
    q42: [0.24220506692960941, 0.63502535709375407, 1.7999999999999738, 1.8, 1.8, 0.63232285170057778]
properties:
  dtheta_plus: 0.52346735138359646
  step_length: 0.29999999999999999
  step_height: 0.050000000000000003
  step_duration: 0.99999976843834515
  speed: 0.30000006946851254
  max_abs_torque: 52.583919411368186
  min_normal_force_mg: 0.58474066288690341
  max_friction_ratio: 0.44370826316625867
  swing_clearance_mid: 0.22207204831773542
  cost_of_transport: 0.56277183941821884
  torque_cost: 2752.8493930251698
  zero_dynamics_eigenvalue: 0.57277819650619066
  impact_friction_ratio: 0.037030886746254543
  liftoff_velocity: 0.3590477854811534
provenance:
  command: rcbf gait library --clearance-floor 0.06 --descent-rate 0.1 --speed-min 0.3 --friction 0.5 --torso-max 0.6 --reach-r1 0.5 --step-first 0.3 --step-spacing 0.05 --step-count 8 --max-seconds 60 --height-min -0.2 --height-max 0.2 --height-spacing 0.05 --out gaits/heights_grid --loads 0,5,10,15,20 (load 15 kg) (step 0.3 m, height 0.05 m, degree 5, started from rabbit_0.30.yaml)
  rcbf_version: 0.1.0
  git: 1323ce1-dirty
  date: 2026-12-22T11:14:33Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 2752.85
  max_constraint_violation: 5.33484e-06
  feasible: true
  evaluations: 1089
  seconds: 0.178408
  nlopt_status: 3
  settings.step_length: 0.3
  settings.step_height: 0.05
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
  constraint.periodicity: 1.2646e-06
  constraint.eigenvalue: -0.327222
  constraint.phase_velocity: -0.942611
  constraint.torque_q31: -0.8782
  constraint.torque_q32: -0.931174
  constraint.torque_q41: -0.880078
  constraint.torque_q42: -0.945357
  constraint.normal_force: -0.384742
  constraint.friction+: -0.0329168
  constraint.friction-: -0.551825
  constraint.torso: -0.481541
  constraint.reach: -0.4
  constraint.clearance: 8.25204e-07
  constraint.corner_current_back: -3.95221
  constraint.corner_target_near: -1.78443
  constraint.clearance_mid: -3.44144
  constraint.swing_descent: -20.9415
  constraint.impact_friction+: -0.536663
  constraint.impact_friction-: -0.462652
  constraint.liftoff: -0.426143
  constraint.speed_min: 5.33484e-06
