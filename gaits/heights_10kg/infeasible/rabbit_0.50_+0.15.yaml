format: rcbf-gait-1
model:
  file: models/rabbit.yaml
  load_mass: 10
  load_position: 0.23999999999999999
  rotor_inertia: false
  femur_length: 0.40000000000000002
  tibia_length: 0.40000000000000002
phase:
  theta_plus: -0.48295594407901804
  theta_minus: 0.21702037537389318
bezier:
  degree: 5
  coefficients:
    q31: [-1.3211852359250167, -2.1401094183894385, -0.50872218451470574, 0.33537584123596242, 0.21810015616509032, -0.24230120965230481]
    q32: [-0.24230120965230481, -1.0522710221222151, 1.2006278965894717, -1.4999999999999998, -1.499999999999998, -1.3211852359250167]
    q41: [0.96960227542942268, 1.2971089372112414, 0, 0.025700106564196242, 1.70481924247179e-21, 0.21178686178982137]
    q42: [0.21178686178982137, 0.53323071592794691, 1.8, 1.6987788023267791, 1.7776986235274077, 0.96960227542942268]
properties:
  dtheta_plus: 0.12877155702314794
  step_length: 0.49999999999999989
  step_height: 0.14999999999999999
  step_duration: 685976.95589405543
  speed: 7.2888745854200617e-07
  max_abs_torque: 54.439656952624382
  min_normal_force_mg: 0.82856458529211696
  max_friction_ratio: 0.38516992836818792
  swing_clearance_mid: 0.23501089915853779
  cost_of_transport: 0.72309643882129226
  torque_cost: 2799687678.7102761
  zero_dynamics_eigenvalue: 0.43997593975625798
  impact_friction_ratio: 0.03701277440487067
  liftoff_velocity: 0.027792330580031985
provenance:
  command: rcbf gait library --clearance-floor 0.06 --descent-rate 0.1 --friction 0.5 --torso-max 0.6 --step-first 0.3 --step-spacing 0.05 --step-count 8 --max-seconds 60 --height-min -0.2 --height-max 0.2 --height-spacing 0.05 --out /tmp/heights_t6 (step 0.5 m, height 0.15 m, degree 5, started from rabbit_0.50_+0.10.yaml)
  rcbf_version: 0.1.0
  git: e2a947f-dirty
  date: 2026-12-22T08:27:53Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 1.50058e+09
  max_constraint_violation: 22.796
  feasible: false
  evaluations: 5697
  seconds: 1.86331
  nlopt_status: 3
  settings.step_length: 0.5
  settings.step_height: 0.15
  settings.stone_width: 0.05
  settings.corner_clearance: 0.02
  settings.speed: free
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
  constraint.periodicity: -0.532387
  constraint.eigenvalue: -0.460024
  constraint.phase_velocity: 22.796
  constraint.torque_q31: -0.66116
  constraint.torque_q32: -0.843676
  constraint.torque_q41: -0.626228
  constraint.torque_q42: -0.976352
  constraint.normal_force: -0.642403
  constraint.friction+: -0.335191
  constraint.friction-: -0.0951174
  constraint.torso: 0.0657457
  constraint.clearance: 0.0993182
  constraint.corner_current_back: -4.317
  constraint.corner_target_near: -1.63605
  constraint.clearance_mid: -3.70022
  constraint.swing_descent: -17.1896
  constraint.impact_friction+: -0.536645
  constraint.impact_friction-: -0.46267
  constraint.liftoff: -0.152278
