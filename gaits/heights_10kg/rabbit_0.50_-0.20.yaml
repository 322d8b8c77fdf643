format: rcbf-gait-1
model:
  file: models/rabbit.yaml
  load_mass: 10
  load_position: 0.23999999999999999
  rotor_inertia: false
  femur_length: 0.40000000000000002
  tibia_length: 0.40000000000000002
phase:
  theta_plus: -0.11652503005703238
  theta_minus: 0.60188194871153511
bezier:
  degree: 5
  coefficients:
    q31: [-0.069729957952037569, 0.1651152715470037, 0.0094339932421286053, 0.3149603943391372, 0.2379117755139849, 0.26211288752039819]
    q32: [0.26211288752039819, 0.16975863062519003, -0.65963452659904132, -0.42832341771035221, -0.3794022909986195, -0.069729957952037569]
    q41: [0.13359386942078416, -0.12577927079962675, 6.8116477875790923e-19, 0.25955878282074596, 0.65556922493735414, 0.90672213601304752]
    q42: [0.90672213601304752, 1.2198625093185436, 1.8, 1.8, 1.1998836472132635, 0.13359386942078416]
properties:
  dtheta_plus: 0.91090144731265699
  step_length: 0.49999999999999989
  step_height: -0.20000000000000001
  step_duration: 0.64208020337573146
  speed: 0.77871891606570942
  max_abs_torque: 36.610483464927036
  min_normal_force_mg: 0.19895683396684596
  max_friction_ratio: 0.30765774367680182
  swing_clearance_mid: 0.23729892513443351
  cost_of_transport: 0.28253460611773412
  torque_cost: 233.71070887877895
  zero_dynamics_eigenvalue: 0.24489617912230735
  impact_friction_ratio: 0.19491818458592081
  liftoff_velocity: 0.68004506614917448
provenance:
  command: rcbf gait library --clearance-floor 0.06 --descent-rate 0.1 --friction 0.5 --step-first 0.3 --step-spacing 0.05 --step-count 8 --max-seconds 60 --height-min -0.2 --height-max 0.2 --height-spacing 0.05 --out /tmp/heights_m10f (step 0.5 m, height -0.2 m, degree 5, started from rabbit_0.50_-0.15.yaml)
  rcbf_version: 0.1.0
  git: 1920049-dirty
  date: 2026-12-22T08:05:36Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 233.71
  max_constraint_violation: 9.29737e-06
  feasible: true
  evaluations: 732
  seconds: 0.176703
  nlopt_status: 3
  settings.step_length: 0.5
  settings.step_height: -0.2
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
  constraint.periodicity: -9.29737e-06
  constraint.eigenvalue: -0.655104
  constraint.phase_velocity: -11.2669
  constraint.torque_q31: -0.994361
  constraint.torque_q32: -0.98869
  constraint.torque_q41: -0.990832
  constraint.torque_q42: -0.94043
  constraint.normal_force: 9.2554e-06
  constraint.friction+: -0.080659
  constraint.friction-: -0.0940325
  constraint.clearance: -3.17603e-07
  constraint.corner_previous_front: -0.022401
  constraint.corner_current_front: -3.86883
  constraint.clearance_mid: -3.74598
  constraint.swing_descent: -6.08142
  constraint.impact_friction+: -0.682082
  constraint.impact_friction-: -0.299446
  constraint.liftoff: -0.257755
