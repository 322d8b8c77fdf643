format: rcbf-gait-1
model:
  file: models/rabbit.yaml
  load_mass: 10
  load_position: 0.23999999999999999
  rotor_inertia: false
  femur_length: 0.40000000000000002
  tibia_length: 0.40000000000000002
phase:
  theta_plus: -0.35816724615741036
  theta_minus: 0.21592511856399366
bezier:
  degree: 5
  coefficients:
    q31: [-1.2350749178509632, -1.9084328976941358, -0.9998968869459135, -0.59808509925254705, 0.30683488818834481, -0.24402864189244497]
    q32: [-0.24402864189244497, -0.9969353747429166, 1.4999999998639213, -1.1518203435800169, -1.499999999975107, -1.2350749178509632]
    q41: [1.2000012, 1.4761147105266017, 3.1638168647429854e-13, 1.7919817782717677, 4.1301758887946069e-12, 0.36609337752577126]
    q42: [0.36609337752577126, 0.81716479535220277, 1.7999999999935845, 1.7999999998666723, 1.7999999999996754, 1.2000012]
properties:
  dtheta_plus: 0.31364924173454328
  step_length: 0.39999999999999986
  step_height: 0.14999999999999999
  step_duration: 459274.45241307834
  speed: 8.7093892964948514e-07
  max_abs_torque: 107.21773005673755
  min_normal_force_mg: 0.86585118993343035
  max_friction_ratio: 0.31255639410521485
  swing_clearance_mid: 0.32457379901563899
  cost_of_transport: 1.0007175144806839
  torque_cost: 4584796117.6373053
  zero_dynamics_eigenvalue: 0.45515390544516171
  impact_friction_ratio: 0.3142728287336754
  liftoff_velocity: 0.05719962129494835
provenance:
  command: rcbf gait library --clearance-floor 0.06 --descent-rate 0.1 --speed-min 0.3 --friction 0.5 --torso-max 0.6 --reach-r1 0.5 --touchdown-forward 0 --contact-pull-mass 200 --step-first 0.3 --step-spacing 0.05 --step-count 8 --max-seconds 60 --height-min -0.2 --height-max 0.2 --height-spacing 0.05 --out gaits/heights_grid_pull --loads 0,5,10,15,20 (load 10 kg) (step 0.4 m, height 0.15 m, degree 5, started from rabbit_0.40_+0.10.yaml)
  rcbf_version: 0.1.0
  git: 36f80cc-dirty
  date: 2026-12-22T13:41:07Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 17393.5
  max_constraint_violation: 0.302541
  feasible: false
  evaluations: 697
  seconds: 0.192823
  nlopt_status: 3
  settings.step_length: 0.4
  settings.step_height: 0.15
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
  constraint.periodicity: -0.302541
  constraint.eigenvalue: -0.444846
  constraint.phase_velocity: -2.01118
  constraint.torque_q31: -0.744188
  constraint.torque_q32: -0.683997
  constraint.torque_q41: -0.00086753
  constraint.torque_q42: -0.956327
  constraint.normal_force: -0.505488
  constraint.friction+: -0.316357
  constraint.friction-: -0.136107
  constraint.torso: 0.0573536
  constraint.contact_pull: -0.290328
  constraint.reach: -7.7836e-07
  constraint.clearance: 0.0514251
  constraint.corner_current_back: -3.95362
  constraint.corner_target_near: -1.79171
  constraint.clearance_mid: -5.49148
  constraint.swing_descent: -23.0289
  constraint.touchdown_forward: -12.7802
  constraint.impact_friction+: -0.177183
  constraint.impact_friction-: -0.776814
  constraint.liftoff: -0.143681
  constraint.speed_min: -0.0212695
