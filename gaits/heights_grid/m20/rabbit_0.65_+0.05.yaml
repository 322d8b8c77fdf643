format: rcbf-gait-1
model:
  file: models/rabbit.yaml
  load_mass: 20
  load_position: 0.23999999999999999
  rotor_inertia: false
  femur_length: 0.40000000000000002
  tibia_length: 0.40000000000000002
phase:
  theta_plus: -0.50445491107423845
  theta_minus: 0.34306690349818669
bezier:
  degree: 5
  coefficients:
    q31: [-1.0954161547413388, -1.0957807817655918, -0.40773195297562764, -0.42521148040586559, -0.92818974456408099, -0.27405651401754461]
    q32: [-0.27405651401754461, 0.32434157901734395, -0.006874236076943996, -1.4962991957062124, -1.5, -1.0954161547413388]
    q41: [0.24269447927632415, 0.77120160826545725, 4.4193895923454058e-17, 2.7346577941092488e-16, 0.83603964135625375, 0.29501882697358595]
    q42: [0.29501882697358595, -0.43399117597042924, 1.7999999999999996, 1.1581385491045648, 0.33054744260489927, 0.24269447927632415]
properties:
  dtheta_plus: 1.7462177753640711
  step_length: 0.6499999999999998
  step_height: 0.050000000000000003
  step_duration: 0.89413605517427064
  speed: 0.72695871756710695
  max_abs_torque: 139.70352860439675
  min_normal_force_mg: 1.0224526785036485
  max_friction_ratio: 0.49998763371911575
  swing_clearance_mid: 0.084748824842152737
  cost_of_transport: 0.44804570057836351
  torque_cost: 3294.8323947528552
  zero_dynamics_eigenvalue: 0.83676934679526183
  impact_friction_ratio: 0.4303056441789852
  liftoff_velocity: 0.40620264487978924
provenance:
  command: rcbf gait library --clearance-floor 0.06 --descent-rate 0.1 --speed-min 0.3 --friction 0.5 --torso-max 0.6 --reach-r1 0.5 --step-first 0.3 --step-spacing 0.05 --step-count 8 --max-seconds 60 --height-min -0.2 --height-max 0.2 --height-spacing 0.05 --out gaits/heights_grid --loads 0,5,10,15,20 (load 20 kg) (step 0.65 m, height 0.05 m, degree 5, started from rabbit_0.65.yaml)
  rcbf_version: 0.1.0
  git: 1323ce1-dirty
  date: 2026-12-22T11:15:29Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 3294.82
  max_constraint_violation: 3.89233e-06
  feasible: true
  evaluations: 597
  seconds: 0.096865
  nlopt_status: 3
  settings.step_length: 0.65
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
  constraint.periodicity: -3.89233e-06
  constraint.eigenvalue: -0.0632307
  constraint.phase_velocity: -7.11292
  constraint.torque_q31: -0.132548
  constraint.torque_q32: -0.831739
  constraint.torque_q41: -0.860045
  constraint.torque_q42: -0.907039
  constraint.normal_force: -0.822444
  constraint.friction+: -0.167207
  constraint.friction-: -8.3072e-06
  constraint.torso: -0.0967578
  constraint.reach: -0.4
  constraint.clearance: -4.82483e-07
  constraint.corner_current_back: -1.08345
  constraint.corner_target_near: -7.06718e-06
  constraint.clearance_mid: -0.694976
  constraint.swing_descent: -3.43257
  constraint.impact_friction+: -0.854548
  constraint.impact_friction-: -0.064019
  constraint.liftoff: -0.163266
  constraint.speed_min: -1.42329
