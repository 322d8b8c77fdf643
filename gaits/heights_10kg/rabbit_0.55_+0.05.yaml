format: rcbf-gait-1
model:
  file: models/rabbit.yaml
  load_mass: 10
  load_position: 0.23999999999999999
  rotor_inertia: false
  femur_length: 0.40000000000000002
  tibia_length: 0.40000000000000002
phase:
  theta_plus: -0.3938339766100466
  theta_minus: 0.3256757354824486
bezier:
  degree: 5
  coefficients:
    q31: [-1.0991767579852612, -1.4042113125681004, -0.60440540455321179, 0.51333358348967761, -0.15319450825118441, -0.11130869404244864]
    q32: [-0.11130869404244864, -0.34596537301732722, -0.29787729486964926, -0.69526420783727994, -1.5, -1.0991767579852612]
    q41: [0.58141484636633378, 0.88554061905335191, 5.2248886369798269e-15, 3.7344157985137044e-16, 8.3917248150378058e-20, 0.044698142665699235]
    q42: [0.044698142665699235, 0.19600531159653631, 1.7999999999999856, 1.7999999999999843, 1.5813259227002341, 0.58141484636633378]
properties:
  dtheta_plus: 0.79818819914119266
  step_length: 0.55000000000000004
  step_height: 0.050000000000000003
  step_duration: 1.2995897491322634
  speed: 0.42321047882013169
  max_abs_torque: 61.34222732454046
  min_normal_force_mg: 0.78730599473168084
  max_friction_ratio: 0.49999994648143237
  swing_clearance_mid: 0.21308557360792565
  cost_of_transport: 0.30144432828718465
  torque_cost: 2123.8788441456641
  zero_dynamics_eigenvalue: 0.48331546668981135
  impact_friction_ratio: 0.30668835402644706
  liftoff_velocity: 0.25894908376102893
provenance:
  command: rcbf gait library --clearance-floor 0.06 --descent-rate 0.1 --friction 0.5 --torso-max 0.6 --step-first 0.3 --step-spacing 0.05 --step-count 8 --max-seconds 60 --height-min -0.2 --height-max 0.2 --height-spacing 0.05 --out /tmp/heights_t6 (step 0.55 m, height 0.05 m, degree 5, started from rabbit_0.55.yaml)
  rcbf_version: 0.1.0
  git: e2a947f-dirty
  date: 2026-12-22T08:27:55Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 2123.87
  max_constraint_violation: 2.67316e-06
  feasible: true
  evaluations: 801
  seconds: 0.292341
  nlopt_status: 3
  settings.step_length: 0.55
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
  constraint.periodicity: -2.67316e-06
  constraint.eigenvalue: -0.416685
  constraint.phase_velocity: -1.60777
  constraint.torque_q31: -0.832759
  constraint.torque_q32: -0.968398
  constraint.torque_q41: -0.928233
  constraint.torque_q42: -0.991545
  constraint.normal_force: -0.587305
  constraint.friction+: 3.98516e-07
  constraint.friction-: -0.326844
  constraint.torso: -0.133932
  constraint.clearance: 8.42876e-09
  constraint.corner_current_back: -3.94055
  constraint.corner_target_near: -7.41998e-08
  constraint.clearance_mid: -3.26171
  constraint.swing_descent: -8.5442
  constraint.impact_friction+: -0.771233
  constraint.impact_friction-: -0.184815
  constraint.liftoff: -0.201748
