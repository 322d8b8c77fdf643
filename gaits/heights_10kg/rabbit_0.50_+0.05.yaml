format: rcbf-gait-1
model:
  file: models/rabbit.yaml
  load_mass: 10
  load_position: 0.23999999999999999
  rotor_inertia: false
  femur_length: 0.40000000000000002
  tibia_length: 0.40000000000000002
phase:
  theta_plus: -0.35989384230228488
  theta_minus: 0.2926946121295419
bezier:
  degree: 5
  coefficients:
    q31: [-1.0168154895077033, -1.2057200072614611, -0.51581814054211106, 0.43910860217199904, -0.13520701150394387, -0.095797436340077091]
    q32: [-0.095797436340077091, -0.3107796185824111, -0.28948849430175139, -0.72133706491390692, -1.5, -1.0168154895077033]
    q41: [0.59707277808219972, 0.73647213835589875, 2.6517351089597056e-18, 7.9003513249841624e-17, 2.4405390902648713e-19, 0.060213580610600767]
    q42: [0.060213580610600767, 0.22330314698248271, 1.7999999999999998, 1.8, 1.8, 0.59707277808219972]
properties:
  dtheta_plus: 0.75889505458427797
  step_length: 0.49999999999999994
  step_height: 0.050000000000000003
  step_duration: 1.2701956164132648
  speed: 0.39364015553122672
  max_abs_torque: 54.677938824906882
  min_normal_force_mg: 0.81411286744614941
  max_friction_ratio: 0.42632166788409015
  swing_clearance_mid: 0.22267546229464949
  cost_of_transport: 0.30117925625738057
  torque_cost: 1845.9403723478108
  zero_dynamics_eigenvalue: 0.51401145308619212
  impact_friction_ratio: 0.2905617786923832
  liftoff_velocity: 0.28203722484653104
provenance:
  command: rcbf gait library --clearance-floor 0.06 --descent-rate 0.1 --friction 0.5 --torso-max 0.6 --step-first 0.3 --step-spacing 0.05 --step-count 8 --max-seconds 60 --height-min -0.2 --height-max 0.2 --height-spacing 0.05 --out /tmp/heights_t6 (step 0.5 m, height 0.05 m, degree 5, started from rabbit_0.50.yaml)
  rcbf_version: 0.1.0
  git: e2a947f-dirty
  date: 2026-12-22T08:27:50Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 1845.94
  max_constraint_violation: 2.96193e-06
  feasible: true
  evaluations: 631
  seconds: 0.147232
  nlopt_status: 3
  settings.step_length: 0.5
  settings.step_height: 0.05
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
  constraint.periodicity: -2.96193e-06
  constraint.eigenvalue: -0.385989
  constraint.phase_velocity: -1.2745
  constraint.torque_q31: -0.867235
  constraint.torque_q32: -0.967288
  constraint.torque_q41: -0.917569
  constraint.torque_q42: -0.981888
  constraint.normal_force: -0.614112
  constraint.friction+: -0.059982
  constraint.friction-: -0.36793
  constraint.torso: -0.259275
  constraint.clearance: -3.18811e-08
  constraint.corner_current_back: -4.29089
  constraint.corner_target_near: -1.66697e-08
  constraint.clearance_mid: -3.45351
  constraint.swing_descent: -10.3272
  constraint.impact_friction+: -0.759164
  constraint.impact_friction-: -0.20112
  constraint.liftoff: -0.238888
