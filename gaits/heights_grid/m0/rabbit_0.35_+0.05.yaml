format: rcbf-gait-1
model:
  file: models/rabbit.yaml
  load_mass: 0
  rotor_inertia: false
  femur_length: 0.40000000000000002
  tibia_length: 0.40000000000000002
phase:
  theta_plus: -0.27038636732878446
  theta_minus: 0.18539730440565744
bezier:
  degree: 5
  coefficients:
    q31: [-0.94722526822755326, -0.87792583624148735, -0.49687870449173627, 0.12878615939198498, -0.25690354968009771, -0.26839365645646041]
    q32: [-0.26839365645646041, -0.43437556956094969, -0.75238448864401719, -1.11144299798304, -1.4999970000014999, -0.94722526822755326]
    q41: [0.63039317403328543, 0.47899771032732019, 0, 1.1772381538295486e-17, 0, 0.1842972939599834]
    q42: [0.1842972939599834, 0.45728713346773409, 1.7999999999999998, 1.8, 1.8, 0.63039317403328543]
properties:
  dtheta_plus: 0.69759506920008663
  step_length: 0.34999999999999998
  step_height: 0.050000000000000003
  step_duration: 0.98712730293053175
  speed: 0.35456419750617607
  max_abs_torque: 41.3485171558631
  min_normal_force_mg: 0.44171762773777773
  max_friction_ratio: 0.50001832922978451
  swing_clearance_mid: 0.21507947640605696
  cost_of_transport: 0.34242242212343266
  torque_cost: 999.46449748732698
  zero_dynamics_eigenvalue: 0.50975913720108634
  impact_friction_ratio: 0.14951365432756719
  liftoff_velocity: 0.43223532859583558
provenance:
  command: rcbf gait library --clearance-floor 0.06 --descent-rate 0.1 --speed-min 0.3 --friction 0.5 --torso-max 0.6 --reach-r1 0.5 --step-first 0.3 --step-spacing 0.05 --step-count 8 --max-seconds 60 --height-min -0.2 --height-max 0.2 --height-spacing 0.05 --out gaits/heights_grid --loads 0,5,10,15,20 (load 0 kg) (step 0.35 m, height 0.05 m, degree 5, started from rabbit_0.35.yaml)
  rcbf_version: 0.1.0
  git: 1323ce1-dirty
  date: 2026-12-22T11:14:56Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 999.465
  max_constraint_violation: 7.90577e-06
  feasible: true
  evaluations: 971
  seconds: 0.156732
  nlopt_status: 3
  settings.step_length: 0.35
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
  constraint.periodicity: 7.29651e-07
  constraint.eigenvalue: -0.390241
  constraint.phase_velocity: -1.70232
  constraint.torque_q31: -0.94759
  constraint.torque_q32: -0.924013
  constraint.torque_q41: -0.957378
  constraint.torque_q42: -0.96082
  constraint.normal_force: -0.241718
  constraint.friction+: 7.90577e-06
  constraint.friction-: -0.358048
  constraint.torso: -0.341931
  constraint.reach: -0.4
  constraint.clearance: 7.88774e-07
  constraint.corner_current_back: -4.1766
  constraint.corner_target_near: -0.269904
  constraint.clearance_mid: -3.30159
  constraint.swing_descent: -16.0522
  constraint.impact_friction+: -0.642373
  constraint.impact_friction-: -0.346633
  constraint.liftoff: -0.43771
  constraint.speed_min: -0.181877
