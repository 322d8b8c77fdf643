format: rcbf-gait-1
model:
  file: models/rabbit.yaml
  load_mass: 5
  load_position: 0.23999999999999999
  rotor_inertia: false
  femur_length: 0.40000000000000002
  tibia_length: 0.40000000000000002
phase:
  theta_plus: -0.099034082103865009
  theta_minus: 0.30815199903934443
bezier:
  degree: 5
  coefficients:
    q31: [-0.069149437247322865, 0.10594609500313507, 0.01813813724491864, 0.21031561963861703, 0.052679645327387566, -0.024189171301671031]
    q32: [-0.024189171301671031, -0.17047781632483017, -0.68155563861362267, -0.55699818898591591, -0.27883928358886539, -0.069149437247322865]
    q41: [0.12545609740149297, -0.074907296463223111, 1.3471973661040431e-16, 0.04572028975327188, 0.52337985778589591, 0.84990772779660806]
    q42: [0.84990772779660806, 1.2528319201882736, 1.8, 1.7178478793877601, 0.79187106282783348, 0.12545609740149297]
properties:
  dtheta_plus: 0.64718971143376791
  step_length: 0.29999999999999988
  step_height: -0.10000000000000001
  step_duration: 0.59636153286005578
  speed: 0.50305055485595662
  max_abs_torque: 20.467726915745867
  min_normal_force_mg: 0.19924864916684712
  max_friction_ratio: 0.23484396010634254
  swing_clearance_mid: 0.20955515013990261
  cost_of_transport: 0.2100107508971675
  torque_cost: 112.17926955840667
  zero_dynamics_eigenvalue: 0.34918614036176959
  impact_friction_ratio: 0.16836111127630271
  liftoff_velocity: 0.70239450460220865
provenance:
  command: rcbf gait library --clearance-floor 0.06 --descent-rate 0.1 --speed-min 0.3 --friction 0.5 --torso-max 0.6 --step-first 0.3 --step-spacing 0.05 --step-count 8 --max-seconds 60 --height-min -0.2 --height-max 0.2 --height-spacing 0.05 --out gaits/heights_grid/m5 (step 0.3 m, height -0.1 m, degree 5, started from rabbit_0.30_-0.05.yaml)
  rcbf_version: 0.1.0
  git: 5f7d850-dirty
  date: 2026-12-22T10:32:16Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 112.179
  max_constraint_violation: 4.01239e-06
  feasible: true
  evaluations: 1513
  seconds: 0.395667
  nlopt_status: 3
  settings.step_length: 0.3
  settings.step_height: -0.1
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
  constraint.periodicity: -4.01239e-06
  constraint.eigenvalue: -0.550814
  constraint.phase_velocity: -4.53108
  constraint.torque_q31: -0.999297
  constraint.torque_q32: -0.995774
  constraint.torque_q41: -0.981381
  constraint.torque_q42: -0.996418
  constraint.normal_force: 1.52459e-06
  constraint.friction+: -0.065366
  constraint.friction-: -0.134465
  constraint.torso: -0.845646
  constraint.clearance: -2.0232e-10
  constraint.corner_previous_front: -0.304128
  constraint.corner_current_front: -2.63087
  constraint.clearance_mid: -3.1911
  constraint.swing_descent: -8.30781
  constraint.impact_friction+: -0.659085
  constraint.impact_friction-: -0.327036
  constraint.liftoff: -0.487319
  constraint.speed_min: -0.676841
