format: rcbf-gait-1
model:
  file: models/rabbit.yaml
  load_mass: 10
  load_position: 0.23999999999999999
  rotor_inertia: false
  femur_length: 0.40000000000000002
  tibia_length: 0.40000000000000002
phase:
  theta_plus: -0.53679149694748141
  theta_minus: 0.26995836505646947
bezier:
  degree: 5
  coefficients:
    q31: [-1.2763349299198261, -2.4625773677288634, -0.43744810377029264, -0.32433297180138609, 0.87271121297302567, 0.033456860358507812]
    q32: [0.033456860358507812, -1.0738777772195074, 1.5, -1.4999999999991875, -1.4999999999943665, -1.2763349299198261]
    q41: [1.1999999999851703, 1.5828944793849578, 4.9114358413593351e-12, 1.1064219668215414, 2.2307294900159036e-12, 0.19391614343640412]
    q42: [0.19391614343640412, 0.4383964198727438, 1.799999999998849, 1.7999999999987695, 0.94337822098103219, 1.1999999999851703]
properties:
  dtheta_plus: 0
  step_length: 0.55000000000000004
  step_height: 0.20000000000000001
  step_duration: 806749.86200395355
  speed: 6.817478699454735e-07
  max_abs_torque: 88.512283782738521
  min_normal_force_mg: 0.80187881254310256
  max_friction_ratio: 0.57930620969707702
  swing_clearance_mid: 0.16939804967158259
  cost_of_transport: 1.1025962128601803
  torque_cost: 7224578563.6258621
  zero_dynamics_eigenvalue: 0.4389213881664028
  impact_friction_ratio: 0.5000000024915715
  liftoff_velocity: 0
provenance:
  command: rcbf gait library --clearance-floor 0.06 --descent-rate 0.1 --friction 0.5 --torso-max 0.6 --step-first 0.3 --step-spacing 0.05 --step-count 8 --max-seconds 60 --height-min -0.2 --height-max 0.2 --height-spacing 0.05 --out /tmp/heights_t6 (step 0.55 m, height 0.2 m, degree 5, started from rabbit_0.55_+0.10.yaml)
  rcbf_version: 0.1.0
  git: e2a947f-dirty
  date: 2026-12-22T08:27:57Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 5.27764e+09
  max_constraint_violation: 67.7841
  feasible: false
  evaluations: 515
  seconds: 0.219527
  nlopt_status: 3
  settings.step_length: 0.55
  settings.step_height: 0.2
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
  constraint.periodicity: -0.561085
  constraint.eigenvalue: -0.461079
  constraint.phase_velocity: 67.7841
  constraint.torque_q31: -0.671073
  constraint.torque_q32: -0.796198
  constraint.torque_q41: -0.472963
  constraint.torque_q42: -0.980984
  constraint.normal_force: -0.603187
  constraint.friction+: -0.42346
  constraint.friction-: 0.0688617
  constraint.torso: 0.00486423
  constraint.clearance: 0.138746
  constraint.corner_current_back: -2.84227
  constraint.corner_target_near: -2.72084
  constraint.clearance_mid: -2.38796
  constraint.swing_descent: -24.7609
  constraint.impact_friction+: 2.22853e-09
  constraint.impact_friction-: -0.894427
  constraint.liftoff: -0.128367
