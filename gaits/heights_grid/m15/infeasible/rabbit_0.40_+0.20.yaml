format: rcbf-gait-1
model:
  file: models/rabbit.yaml
  load_mass: 15
  load_position: 0.23999999999999999
  rotor_inertia: false
  femur_length: 0.40000000000000002
  tibia_length: 0.40000000000000002
phase:
  theta_plus: -0.57131924433861037
  theta_minus: 0.020773411325853489
bezier:
  degree: 5
  coefficients:
    q31: [-1.3633379976377877, -2.22079914419017, -0.61657795357155853, 0.095164548698342663, 0.20711743722279438, -0.38115212192994313]
    q32: [-0.38115212192994313, -1.2910383526994706, 1.4999999910348825, -1.4999999989047588, -1.499999994559351, -1.3633379976377877]
    q41: [0.962569803104523, 1.1282005116944385, 0, 0, 0, 0.18238336301776173]
    q42: [0.18238336301776173, 0.43575609148516792, 1.8, 1.8, 1.8, 0.962569803104523]
properties:
  dtheta_plus: 0
  step_length: 0.40000000000000002
  step_height: 0.20000000000000001
  step_duration: 592092.65566446318
  speed: 6.7556994023360867e-07
  max_abs_torque: 182.78409991262151
  min_normal_force_mg: 0.2552698092696023
  max_friction_ratio: 2.4541844076797954
  swing_clearance_mid: 0.23247905328346266
  cost_of_transport: 2.0759084222931272
  torque_cost: 15088282787.563602
  zero_dynamics_eigenvalue: 0.495700828386055
  impact_friction_ratio: 0.072474312465199864
  liftoff_velocity: 0
provenance:
  command: rcbf gait library --clearance-floor 0.06 --descent-rate 0.1 --speed-min 0.3 --friction 0.5 --torso-max 0.6 --reach-r1 0.5 --step-first 0.35 --step-spacing 0.05 --step-count 7 --max-seconds 60 --height-min -0.2 --height-max 0.2 --height-spacing 0.05 --out gaits/heights_grid/m15 --fallback gaits/heights_grid/m10 (step 0.4 m, height 0.2 m, degree 5, started from rabbit_0.40_+0.10.yaml)
  rcbf_version: 0.1.0
  git: 62c4aaf-dirty
  date: 2026-12-22T10:58:27Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 1.36883e+10
  max_constraint_violation: 301.924
  feasible: false
  evaluations: 779
  seconds: 0.202702
  nlopt_status: "stopped: nlopt roundoff-limited"
  settings.step_length: 0.4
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
  constraint.periodicity: -1.45444
  constraint.eigenvalue: -0.404299
  constraint.phase_velocity: 301.924
  constraint.torque_q31: 0.434832
  constraint.torque_q32: -0.338923
  constraint.torque_q41: -0.589985
  constraint.torque_q42: -0.97486
  constraint.normal_force: -0.0572035
  constraint.friction+: -0.447397
  constraint.friction-: 0.592804
  constraint.torso: 0.0707062
  constraint.reach: -0.4
  constraint.clearance: 0.269681
  constraint.corner_current_back: -4.61377
  constraint.corner_target_near: -1.4946
  constraint.clearance_mid: -3.64958
  constraint.swing_descent: -21.5387
  constraint.impact_friction+: -0.570977
  constraint.impact_friction-: -0.426407
  constraint.liftoff: -0.199787
  constraint.speed_min: 0.999997
