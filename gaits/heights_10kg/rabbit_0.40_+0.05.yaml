format: rcbf-gait-1
model:
  file: models/rabbit.yaml
  load_mass: 10
  load_position: 0.23999999999999999
  rotor_inertia: false
  femur_length: 0.40000000000000002
  tibia_length: 0.40000000000000002
phase:
  theta_plus: -0.30443169568732636
  theta_minus: 0.21574225062177016
bezier:
  degree: 5
  coefficients:
    q31: [-0.91109273734186735, -0.92797177807172693, -0.44066860789076762, 0.31410313500715759, -0.18159111837762867, -0.16427046428804803]
    q32: [-0.16427046428804803, -0.35892272715651241, -0.39110816105656754, -1.0414664069006259, -1.5, -0.91109273734186735]
    q41: [0.59730600678231227, 0.53424397452388028, 0, 1.9575202424476337e-14, 1.7081008492468476e-14, 0.14400935329286665]
    q42: [0.14400935329286665, 0.39635692781889797, 1.8, 1.8, 1.8, 0.59730600678231227]
properties:
  dtheta_plus: 0.68036564770400665
  step_length: 0.40000000000000008
  step_height: 0.050000000000000003
  step_duration: 1.1756954945052411
  speed: 0.34022414976450088
  max_abs_torque: 48.632531870353965
  min_normal_force_mg: 0.75993640511623495
  max_friction_ratio: 0.40643866280419993
  swing_clearance_mid: 0.21479790233954071
  cost_of_transport: 0.35461889731724977
  torque_cost: 1740.6447321312526
  zero_dynamics_eigenvalue: 0.55688177175521048
  impact_friction_ratio: 0.16703186029441935
  liftoff_velocity: 0.3424240183317161
provenance:
  command: rcbf gait library --clearance-floor 0.06 --descent-rate 0.1 --friction 0.5 --step-first 0.3 --step-spacing 0.05 --step-count 8 --max-seconds 60 --height-min -0.2 --height-max 0.2 --height-spacing 0.05 --out /tmp/heights_m10f (step 0.4 m, height 0.05 m, degree 5, started from rabbit_0.40.yaml)
  rcbf_version: 0.1.0
  git: 1920049-dirty
  date: 2026-12-22T08:05:26Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 1740.64
  max_constraint_violation: 2.63899e-06
  feasible: true
  evaluations: 1533
  seconds: 0.381593
  nlopt_status: 3
  settings.step_length: 0.4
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
  constraint.periodicity: -2.63899e-06
  constraint.eigenvalue: -0.343118
  constraint.phase_velocity: -0.908612
  constraint.torque_q31: -0.896098
  constraint.torque_q32: -0.938124
  constraint.torque_q41: -0.912211
  constraint.torque_q42: -0.968544
  constraint.normal_force: -0.559935
  constraint.friction+: -0.0710999
  constraint.friction-: -0.404194
  constraint.clearance: 1.14826e-08
  constraint.corner_current_back: -4.2156
  constraint.corner_target_near: -0.30007
  constraint.clearance_mid: -3.29596
  constraint.swing_descent: -14.1275
  constraint.impact_friction+: -0.657917
  constraint.impact_friction-: -0.328418
  constraint.liftoff: -0.334561
