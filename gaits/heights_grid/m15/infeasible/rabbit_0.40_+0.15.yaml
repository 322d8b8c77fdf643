format: rcbf-gait-1
model:
  file: models/rabbit.yaml
  load_mass: 15
  load_position: 0.23999999999999999
  rotor_inertia: false
  femur_length: 0.40000000000000002
  tibia_length: 0.40000000000000002
phase:
  theta_plus: -0.33716934933387754
  theta_minus: 0.23068372545544807
bezier:
  degree: 5
  coefficients:
    q31: [-1.0724240576492821, -1.7861163657019583, -1.0798996673438244, 0.30173397011568476, 0.6476792514184524, -0.025806170408905343]
    q32: [-0.025806170408905343, -0.79580231958967529, 1.4999999999811819, -1.152879008880664, -1.4999347412752577, -1.0724240576492821]
    q41: [1.2000012, 1.3608052514864208, 5.735366427548306e-12, 6.967350320335129e-10, 0.0025695741874995487, 0.24247157509789752]
    q42: [0.24247157509789752, 0.49588453911132957, 1.7999999999989345, 1.5961001783448627, 1.799999999067222, 1.2000012]
properties:
  dtheta_plus: 0.26084190216092962
  step_length: 0.39999999999999997
  step_height: 0.14999999999999999
  step_duration: 493086.27481663512
  speed: 8.1121706368474495e-07
  max_abs_torque: 106.86145614351088
  min_normal_force_mg: 1.2760029542643416
  max_friction_ratio: 0.27698756126215068
  swing_clearance_mid: 0.34548595285894268
  cost_of_transport: 1.2384158873693758
  torque_cost: 3541234402.6658673
  zero_dynamics_eigenvalue: 0.54925812202071012
  impact_friction_ratio: 0.48560158841869755
  liftoff_velocity: 0.04885870031324617
provenance:
  command: rcbf gait library --clearance-floor 0.06 --descent-rate 0.1 --speed-min 0.3 --friction 0.5 --torso-max 0.6 --step-first 0.35 --step-spacing 0.05 --step-count 7 --max-seconds 60 --height-min -0.2 --height-max 0.2 --height-spacing 0.05 --out gaits/heights_grid/m15 (step 0.4 m, height 0.15 m, degree 5, started from rabbit_0.40_+0.10.yaml)
  rcbf_version: 0.1.0
  git: 5f7d850-dirty
  date: 2026-12-22T10:33:22Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 19946.1
  max_constraint_violation: 0.289333
  feasible: false
  evaluations: 1645
  seconds: 0.432508
  nlopt_status: 3
  settings.step_length: 0.4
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
  constraint.periodicity: -0.289333
  constraint.eigenvalue: -0.350742
  constraint.phase_velocity: -2.04682
  constraint.torque_q31: -0.211131
  constraint.torque_q32: -0.712028
  constraint.torque_q41: 0.000856825
  constraint.torque_q42: -0.963584
  constraint.normal_force: -1.01571
  constraint.friction+: -0.202918
  constraint.friction-: -0.194499
  constraint.torso: 0.0037835
  constraint.clearance: 0.0480151
  constraint.corner_current_back: -4.39022
  constraint.corner_target_near: -2.60048
  constraint.clearance_mid: -5.90972
  constraint.swing_descent: -28.3535
  constraint.impact_friction+: -0.0129521
  constraint.impact_friction-: -0.886596
  constraint.liftoff: -0.173736
  constraint.speed_min: 0.010787
