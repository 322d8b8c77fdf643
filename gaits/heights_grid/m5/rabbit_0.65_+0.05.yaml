format: rcbf-gait-1
model:
  file: models/rabbit.yaml
  load_mass: 5
  load_position: 0.23999999999999999
  rotor_inertia: false
  femur_length: 0.40000000000000002
  tibia_length: 0.40000000000000002
phase:
  theta_plus: -0.49748089361109216
  theta_minus: 0.3504003237216079
bezier:
  degree: 5
  coefficients:
    q31: [-1.231934714426099, -1.3201999782716589, -0.91783668136896879, 0.093613914494896269, -0.94128582087147028, -0.36298058631253138]
    q32: [-0.36298058631253138, 0.16938453608092474, -0.57311816204903809, -1.1051581178087848, -1.5, -1.231934714426099]
    q41: [0.29615420075805932, 0.78125687001990562, 0, 8.9997250645769411e-21, 0.8944733051676228, 0.25400837919632419]
    q42: [0.25400837919632419, -0.55949293965454316, 1.8, 1.6242539477206053, 0.32543724600626572, 0.29615420075805932]
properties:
  dtheta_plus: 1.5035276578950523
  step_length: 0.64999999999999991
  step_height: 0.050000000000000003
  step_duration: 1.1004641026335573
  speed: 0.59065988471996789
  max_abs_torque: 113.35735733238366
  min_normal_force_mg: 0.85686137925426664
  max_friction_ratio: 0.49999997317301026
  swing_clearance_mid: 0.1105342913507234
  cost_of_transport: 0.307916314259081
  torque_cost: 2158.0246775675032
  zero_dynamics_eigenvalue: 0.72718429619156777
  impact_friction_ratio: 0.37838785969129946
  liftoff_velocity: 0.34174948760261897
provenance:
  command: rcbf gait library --clearance-floor 0.06 --descent-rate 0.1 --speed-min 0.3 --friction 0.5 --torso-max 0.6 --reach-r1 0.5 --step-first 0.3 --step-spacing 0.05 --step-count 8 --max-seconds 60 --height-min -0.2 --height-max 0.2 --height-spacing 0.05 --out gaits/heights_grid --loads 0,5,10,15,20 (load 5 kg) (step 0.65 m, height 0.05 m, degree 5, started from rabbit_0.65.yaml)
  rcbf_version: 0.1.0
  git: 1323ce1-dirty
  date: 2026-12-22T11:14:28Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 2158.02
  max_constraint_violation: 5.75646e-07
  feasible: true
  evaluations: 5158
  seconds: 0.824642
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
  constraint.periodicity: -5.75646e-07
  constraint.eigenvalue: -0.172816
  constraint.phase_velocity: -3.83011
  constraint.torque_q31: -0.428892
  constraint.torque_q32: -0.850807
  constraint.torque_q41: -0.933642
  constraint.torque_q42: -0.919396
  constraint.normal_force: -0.656861
  constraint.friction+: -0.0805296
  constraint.friction-: 2.92159e-07
  constraint.torso: 1.22188e-09
  constraint.reach: -0.4
  constraint.clearance: -4.11606e-09
  constraint.corner_current_back: -1.62444
  constraint.corner_target_near: -5.05608e-09
  constraint.clearance_mid: -1.21069
  constraint.swing_descent: -3.68876
  constraint.impact_friction+: -0.821542
  constraint.impact_friction-: -0.113742
  constraint.liftoff: -0.17191
  constraint.speed_min: -0.96888
