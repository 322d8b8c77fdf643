format: rcbf-gait-1
model:
  file: models/rabbit.yaml
  load_mass: 15
  load_position: 0.23999999999999999
  rotor_inertia: false
  femur_length: 0.40000000000000002
  tibia_length: 0.40000000000000002
phase:
  theta_plus: -0.34807968060799421
  theta_minus: 0.2615625580339403
bezier:
  degree: 5
  coefficients:
    q31: [-1.129871589432117, -1.6579272830507579, -0.89446980072514981, 0.44338204980658863, 0.19136974362862372, -0.11633924029727208]
    q32: [-0.11633924029727208, -0.65600200870705494, 1.2170379265930669, -1.2656150150945993, -1.5, -1.129871589432117]
    q41: [0.93571059610778728, 1.1188519956196286, 0, 0, 1.6379499617530033e-19, 0.12793037512196642]
    q42: [0.12793037512196642, 0.31987361310124901, 1.8, 0.93095033452440967, 1.8, 0.93571059610778728]
properties:
  dtheta_plus: 0.5137565641471693
  step_length: 0.44999999999999984
  step_height: 0.10000000000000001
  step_duration: 1.461262020998441
  speed: 0.30795298415579636
  max_abs_torque: 115.35073980941004
  min_normal_force_mg: 1.1294430166898277
  max_friction_ratio: 0.37574403042799565
  swing_clearance_mid: 0.21279743914805771
  cost_of_transport: 0.63171300715806178
  torque_cost: 7647.295163599395
  zero_dynamics_eigenvalue: 0.5316010470341701
  impact_friction_ratio: 0.11849522823001786
  liftoff_velocity: 0.11404247396189041
provenance:
  command: rcbf gait library --clearance-floor 0.06 --descent-rate 0.1 --speed-min 0.3 --friction 0.5 --torso-max 0.6 --reach-r1 0.5 --step-first 0.3 --step-spacing 0.05 --step-count 8 --max-seconds 60 --height-min -0.2 --height-max 0.2 --height-spacing 0.05 --out gaits/heights_grid --loads 0,5,10,15,20 (load 15 kg) (step 0.45 m, height 0.1 m, degree 5, started from rabbit_0.45_+0.05.yaml)
  rcbf_version: 0.1.0
  git: 1323ce1-dirty
  date: 2026-12-22T11:14:41Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 7647.3
  max_constraint_violation: 4.39915e-06
  feasible: true
  evaluations: 5135
  seconds: 0.835066
  nlopt_status: 3
  settings.step_length: 0.45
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
  constraint.periodicity: 1.70534e-06
  constraint.eigenvalue: -0.368399
  constraint.phase_velocity: -0.584204
  constraint.torque_q31: -0.822802
  constraint.torque_q32: -0.744602
  constraint.torque_q41: -0.408634
  constraint.torque_q42: -0.964404
  constraint.normal_force: -0.929443
  constraint.friction+: -0.355206
  constraint.friction-: -0.232076
  constraint.torso: 4.39915e-06
  constraint.reach: -4.20573e-09
  constraint.clearance: -9.29058e-08
  constraint.corner_current_back: -2.89828
  constraint.corner_target_near: -2.25688
  constraint.clearance_mid: -3.25595
  constraint.swing_descent: -19.4092
  constraint.impact_friction+: -0.378854
  constraint.impact_friction-: -0.614198
  constraint.liftoff: -0.171078
  constraint.speed_min: -0.0264621
