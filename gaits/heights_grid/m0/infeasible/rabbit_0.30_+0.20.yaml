format: rcbf-gait-1
model:
  file: models/rabbit.yaml
  load_mass: 0
  rotor_inertia: false
  femur_length: 0.40000000000000002
  tibia_length: 0.40000000000000002
phase:
  theta_plus: -0.53388409730344211
  theta_minus: -0.051287989912477239
bezier:
  degree: 5
  coefficients:
    q31: [-0.8524955304362194, -1.6004359671844588, 0.12275284411818785, 0.25607965997066567, 0.67026392777067823, -0.033177487819585072]
    q32: [-0.033177487819585072, -0.96576691096869283, -0.27148077810279914, -0.54953797633655521, -1.5, -0.8524955304362194]
    q41: [1.1667659803793382, 1.3762033391311577, 0, 0.35452042556309576, 6.8209327075408055e-15, 0.4933221099279993]
    q42: [0.4933221099279993, 1.0699900429838014, 1.8, 1.7999999999999903, 1.7999999999999758, 1.1667659803793382]
properties:
  dtheta_plus: 0
  step_length: 0.29999999999999993
  step_height: 0.20000000000000001
  step_duration: 482596.10739096528
  speed: 6.2163783628897179e-07
  max_abs_torque: 191.30179054917156
  min_normal_force_mg: -0.40930375450470241
  max_friction_ratio: 325.78831252559792
  swing_clearance_mid: 0.22430777914429195
  cost_of_transport: 2.3502103578356119
  torque_cost: 17120850089.577787
  zero_dynamics_eigenvalue: 0.48315010900548006
  impact_friction_ratio: 0.26146290092000246
  liftoff_velocity: 0
provenance:
  command: rcbf gait library --clearance-floor 0.06 --descent-rate 0.1 --speed-min 0.3 --friction 0.5 --torso-max 0.6 --step-first 0.3 --step-spacing 0.05 --step-count 8 --max-seconds 60 --height-min -0.2 --height-max 0.2 --height-spacing 0.05 --out gaits/heights_grid/m0 (step 0.3 m, height 0.2 m, degree 5, started from rabbit_0.30_+0.10.yaml)
  rcbf_version: 0.1.0
  git: 5f7d850-dirty
  date: 2026-12-22T10:31:40Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 1.68667e+10
  max_constraint_violation: 410.985
  feasible: false
  evaluations: 1001
  seconds: 0.261914
  nlopt_status: "stopped: nlopt roundoff-limited"
  settings.step_length: 0.3
  settings.step_height: 0.2
  settings.stone_width: 0.05
  settings.corner_clearance: 0.02
  settings.speed: free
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
  constraint.periodicity: -2.31078
  constraint.eigenvalue: -0.41685
  constraint.phase_velocity: 410.985
  constraint.torque_q31: 0.596153
  constraint.torque_q32: -0.513388
  constraint.torque_q41: -0.708707
  constraint.torque_q42: -0.987317
  constraint.normal_force: 0.6051
  constraint.friction+: -0.145818
  constraint.friction-: 0.739357
  constraint.torso: 3.86941e-05
  constraint.clearance: 0.203981
  constraint.corner_current_back: -4.63341
  constraint.corner_target_near: -3.52615
  constraint.clearance_mid: -3.48616
  constraint.swing_descent: -47.1573
  constraint.impact_friction+: -0.230779
  constraint.impact_friction-: -0.736698
  constraint.liftoff: -0.358563
  constraint.speed_min: 0.999998
