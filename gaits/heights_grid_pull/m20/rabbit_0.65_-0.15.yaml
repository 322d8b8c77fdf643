format: rcbf-gait-1
model:
  file: models/rabbit.yaml
  load_mass: 20
  load_position: 0.23999999999999999
  rotor_inertia: false
  femur_length: 0.40000000000000002
  tibia_length: 0.40000000000000002
phase:
  theta_plus: -0.28567644393543112
  theta_minus: 0.60225529285177271
bezier:
  degree: 5
  coefficients:
    q31: [-0.10110125230193032, -0.23214610850056269, 0.044067990373366665, 0.38492926696692414, 0.39609304298238823, 0.43021929194509612]
    q32: [0.43021929194509612, 0.12296973769505659, -0.57418903172515934, -0.98701471458725221, -0.14614671712374921, -0.10110125230193032]
    q41: [0.0016918752851747204, -0.10749655721260536, 2.5230395699318473e-16, 0.28219216111834539, 0.59777641543112947, 0.71491426036552952]
    q42: [0.71491426036552952, 0.83352757908652997, 1.7880924569580907, 1.8, 0, 0.0016918752851747204]
properties:
  dtheta_plus: 0.75858537970575879
  step_length: 0.64999999999999991
  step_height: -0.14999999999999999
  step_duration: 1.5844526629517171
  speed: 0.41023630127838495
  max_abs_torque: 84.540204504898242
  min_normal_force_mg: 1.1666300123564255
  max_friction_ratio: 0.49999964654502999
  swing_clearance_mid: 0.14423229013987993
  cost_of_transport: 0.30398559659850433
  torque_cost: 3243.0233060695568
  zero_dynamics_eigenvalue: 0.42552895867284374
  impact_friction_ratio: 0.27751386695377483
  liftoff_velocity: 0.43867735137692276
provenance:
  command: rcbf gait library --clearance-floor 0.06 --descent-rate 0.1 --speed-min 0.3 --friction 0.5 --torso-max 0.6 --reach-r1 0.5 --touchdown-forward 0 --contact-pull-mass 200 --step-first 0.3 --step-spacing 0.05 --step-count 8 --max-seconds 60 --height-min -0.2 --height-max 0.2 --height-spacing 0.05 --out gaits/heights_grid_pull --loads 0,5,10,15,20 (load 20 kg) (step 0.65 m, height -0.15 m, degree 5, started from rabbit_0.65_-0.10.yaml)
  rcbf_version: 0.1.0
  git: 36f80cc-dirty
  date: 2026-12-22T13:44:23Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 3243.01
  max_constraint_violation: 6.38135e-06
  feasible: true
  evaluations: 1870
  seconds: 0.296348
  nlopt_status: 3
  settings.step_length: 0.65
  settings.step_height: -0.15
  settings.stone_width: 0.05
  settings.corner_clearance: 0.02
  settings.speed: free
  settings.reach_R1: 0.5
  settings.speed_min: 0.3
  settings.contact_pull_mass: 200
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
  constraint.periodicity: -6.38135e-06
  constraint.eigenvalue: -0.474471
  constraint.phase_velocity: -0.000211839
  constraint.torque_q31: -0.783832
  constraint.torque_q32: -0.972114
  constraint.torque_q41: -0.684062
  constraint.torque_q42: -0.987083
  constraint.normal_force: -0.968144
  constraint.friction+: -3.17779e-07
  constraint.friction-: -0.451608
  constraint.torso: -0.622784
  constraint.contact_pull: 5.55718e-06
  constraint.reach: -0.4
  constraint.clearance: -0.0398543
  constraint.corner_previous_front: 3.21263e-07
  constraint.corner_current_front: -2.77885
  constraint.clearance_mid: -1.88465
  constraint.swing_descent: -5.66655
  constraint.touchdown_forward: -2.13384e-06
  constraint.impact_friction+: -0.7492
  constraint.impact_friction-: -0.214384
  constraint.liftoff: -0.232858
  constraint.speed_min: -0.367565
