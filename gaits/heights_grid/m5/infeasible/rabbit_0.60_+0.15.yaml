format: rcbf-gait-1
model:
  file: models/rabbit.yaml
  load_mass: 5
  load_position: 0.23999999999999999
  rotor_inertia: false
  femur_length: 0.40000000000000002
  tibia_length: 0.40000000000000002
phase:
  theta_plus: -0.50988625349102368
  theta_minus: 0.33317420558021116
bezier:
  degree: 5
  coefficients:
    q31: [-1.4899435224176525, -2.1692972535702708, -0.16039281527194679, -0.10558318113649121, 0.067817441839647191, -0.16440257347052278]
    q32: [-0.16440257347052278, -0.61873120692482364, 1.5, -1.4999999999768536, -1.4999999998543034, -1.4899435224176525]
    q41: [1.0429575137128759, 1.5766406497503573, 4.4049166870954302e-12, 0, 2.8258522788199205e-10, 0.077996533961086453]
    q42: [0.077996533961086453, 0.22216421106207473, 1.8, 1.7999999998968466, 1.7999999999294638, 1.0429575137128759]
properties:
  dtheta_plus: 0.50918115180502388
  step_length: 0.59999999999999998
  step_height: 0.14999999999999999
  step_duration: 685689.58750367898
  speed: 8.750315170810156e-07
  max_abs_torque: 75.999148123220664
  min_normal_force_mg: 0.75777236071077225
  max_friction_ratio: 0.39889043423409043
  swing_clearance_mid: 0.29700328617434829
  cost_of_transport: 0.5112839963785748
  torque_cost: 1489383830.6215532
  zero_dynamics_eigenvalue: 0.36020244208900443
  impact_friction_ratio: 0.36483657542285103
  liftoff_velocity: 0.055527314339508485
provenance:
  command: rcbf gait library --clearance-floor 0.06 --descent-rate 0.1 --speed-min 0.3 --friction 0.5 --torso-max 0.6 --step-first 0.3 --step-spacing 0.05 --step-count 8 --max-seconds 60 --height-min -0.2 --height-max 0.2 --height-spacing 0.05 --out gaits/heights_grid/m5 (step 0.6 m, height 0.15 m, degree 5, started from rabbit_0.60_+0.10.yaml)
  rcbf_version: 0.1.0
  git: 5f7d850-dirty
  date: 2026-12-22T10:32:36Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 7.81289e+08
  max_constraint_violation: 17.5947
  feasible: false
  evaluations: 850
  seconds: 0.213255
  nlopt_status: 3
  settings.step_length: 0.6
  settings.step_height: 0.15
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
  constraint.periodicity: -0.388178
  constraint.eigenvalue: -0.539798
  constraint.phase_velocity: 17.5947
  constraint.torque_q31: -0.785367
  constraint.torque_q32: -0.740871
  constraint.torque_q41: -0.387907
  constraint.torque_q42: -0.961838
  constraint.normal_force: -0.566689
  constraint.friction+: -0.20337
  constraint.friction-: -0.0202119
  constraint.torso: 0.027273
  constraint.clearance: 0.103942
  constraint.corner_current_back: -4.62258
  constraint.corner_target_near: 3.09205e-09
  constraint.clearance_mid: -4.94007
  constraint.swing_descent: -9.35807
  constraint.impact_friction+: -0.812454
  constraint.impact_friction-: -0.126977
  constraint.liftoff: -0.0764972
  constraint.speed_min: 0.999995
