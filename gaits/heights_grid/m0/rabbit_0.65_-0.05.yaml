format: rcbf-gait-1
model:
  file: models/rabbit.yaml
  load_mass: 0
  rotor_inertia: false
  femur_length: 0.40000000000000002
  tibia_length: 0.40000000000000002
phase:
  theta_plus: -0.33727219378896456
  theta_minus: 0.50486396677970569
bezier:
  degree: 5
  coefficients:
    q31: [-0.80635149357978086, -0.93059889063585699, -0.283707260112183, 0.034517220589215449, -0.019881447687663444, 0.13996347245754659]
    q32: [0.13996347245754659, -0.057391476789155627, 0.37155181927373815, -0.77415488657600195, -1.0859836970737848, -0.80635149357978086]
    q41: [0.22470721373438862, 0.369534072315713, 6.5965655382744029e-17, 0, 2.8302758899555192e-17, 0.016349602797074203]
    q42: [0.016349602797074203, 0.2308505263903361, 0.24310452377685351, 1.8, 1.1854351147667148, 0.22470721373438862]
properties:
  dtheta_plus: 1.0226918331575376
  step_length: 0.65000000000000002
  step_height: -0.050000000000000003
  step_duration: 0.96389062239762435
  speed: 0.67435037222704908
  max_abs_torque: 28.183003889877327
  min_normal_force_mg: 0.40508201650895387
  max_friction_ratio: 0.50001573284754697
  swing_clearance_mid: 0.13004024092488758
  cost_of_transport: 0.12622992552154244
  torque_cost: 336.3791512351097
  zero_dynamics_eigenvalue: 0.41333351081937741
  impact_friction_ratio: 0.50000214329977288
  liftoff_velocity: 0.54134495396951843
provenance:
  command: rcbf gait library --clearance-floor 0.06 --descent-rate 0.1 --speed-min 0.3 --friction 0.5 --torso-max 0.6 --step-first 0.3 --step-spacing 0.05 --step-count 8 --max-seconds 60 --height-min -0.2 --height-max 0.2 --height-spacing 0.05 --out gaits/heights_grid/m0 (step 0.65 m, height -0.05 m, degree 5, started from rabbit_0.65.yaml)
  rcbf_version: 0.1.0
  git: 5f7d850-dirty
  date: 2026-12-22T10:32:08Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 336.38
  max_constraint_violation: 6.4257e-06
  feasible: true
  evaluations: 681
  seconds: 0.164426
  nlopt_status: 3
  settings.step_length: 0.65
  settings.step_height: -0.05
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
  constraint.periodicity: 1.14583e-06
  constraint.eigenvalue: -0.486666
  constraint.phase_velocity: -7.29598
  constraint.torque_q31: -0.964699
  constraint.torque_q32: -0.970572
  constraint.torque_q41: -0.997906
  constraint.torque_q42: -0.997549
  constraint.normal_force: -0.205082
  constraint.friction+: 6.4257e-06
  constraint.friction-: -0.282703
  constraint.torso: -0.288567
  constraint.clearance: 1.67524e-06
  constraint.corner_previous_front: -0.493103
  constraint.corner_current_front: -1.70624
  constraint.clearance_mid: -1.6008
  constraint.swing_descent: -2.15734
  constraint.impact_friction+: -0.894428
  constraint.impact_friction-: 1.91702e-06
  constraint.liftoff: -0.270151
  constraint.speed_min: -1.24783
