format: rcbf-gait-1
model:
  file: models/rabbit.yaml
  load_mass: 20
  load_position: 0.23999999999999999
  rotor_inertia: false
  femur_length: 0.40000000000000002
  tibia_length: 0.40000000000000002
phase:
  theta_plus: -0.2585310241387172
  theta_minus: 0.44748410035921882
bezier:
  degree: 5
  coefficients:
    q31: [-0.33049647443238378, -0.1016987585172498, 0.025880836082414434, 0.045474591172063587, 0.21141937506962957, 0.43289360106106406]
    q32: [0.43289360106106406, 0.45463460928010957, -0.052384382796926088, -0.93103795961039926, -0.79409478945977774, -0.33049647443238378]
    q41: [0.15530662829722097, -0.009549345706300727, 1.1970481368834586e-17, 0, 2.6989857831311026e-17, 0.04055672630619734]
    q42: [0.04055672630619734, 0.22940515132618938, 1.7999999999999998, 1.8, 1.238915162758685, 0.15530662829722097]
properties:
  dtheta_plus: 1.1289617727066292
  step_length: 0.54999999999999993
  step_height: -0.050000000000000003
  step_duration: 0.8558252657813753
  speed: 0.64265454876217698
  max_abs_torque: 23.77398795040671
  min_normal_force_mg: 0.74178846785032804
  max_friction_ratio: 0.50001013200349986
  swing_clearance_mid: 0.21719041277556594
  cost_of_transport: 0.16167763577241187
  torque_cost: 136.89480512708391
  zero_dynamics_eigenvalue: 0.48797991767076776
  impact_friction_ratio: 0.35668205750487203
  liftoff_velocity: 0.58793216148892391
provenance:
  command: rcbf gait library --clearance-floor 0.06 --descent-rate 0.1 --speed-min 0.3 --friction 0.5 --torso-max 0.6 --reach-r1 0.5 --step-first 0.35 --step-spacing 0.05 --step-count 7 --max-seconds 60 --height-min -0.2 --height-max 0.2 --height-spacing 0.05 --out gaits/heights_grid/m20 --fallback gaits/heights_grid/m15 (step 0.55 m, height -0.05 m, degree 5, started from rabbit_0.55.yaml)
  rcbf_version: 0.1.0
  git: 62c4aaf-dirty
  date: 2026-12-22T10:59:11Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 136.895
  max_constraint_violation: 7.47428e-06
  feasible: true
  evaluations: 750
  seconds: 0.117346
  nlopt_status: 3
  settings.step_length: 0.55
  settings.step_height: -0.05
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
  constraint.periodicity: 5.42272e-07
  constraint.eigenvalue: -0.41202
  constraint.phase_velocity: -6.19812
  constraint.torque_q31: -0.992522
  constraint.torque_q32: -0.99498
  constraint.torque_q41: -0.999072
  constraint.torque_q42: -0.97488
  constraint.normal_force: -0.541789
  constraint.friction+: 7.47428e-06
  constraint.friction-: -0.381168
  constraint.torso: -0.884291
  constraint.reach: -0.4
  constraint.clearance: 1.16585e-06
  constraint.corner_previous_front: -0.824694
  constraint.corner_current_front: -3.18351
  constraint.clearance_mid: -3.34381
  constraint.swing_descent: -2.20261
  constraint.impact_friction+: -0.806891
  constraint.impact_friction-: -0.134988
  constraint.liftoff: -0.295082
  constraint.speed_min: -1.14218
