format: rcbf-gait-1
model:
  file: models/rabbit.yaml
  load_mass: 5
  load_position: 0.23999999999999999
  rotor_inertia: false
  femur_length: 0.40000000000000002
  tibia_length: 0.40000000000000002
phase:
  theta_plus: -0.3158139071316039
  theta_minus: 0.32036662140278405
bezier:
  degree: 5
  coefficients:
    q31: [-0.56838241972993409, -0.71845339460597568, -0.37604336880567124, 0.30421034968238841, 0.0094877022554768035, 0.11243576423866231]
    q32: [0.11243576423866231, 0.058804723339895545, -0.10701882809181941, -0.83809033078328665, -0.64606314459605074, -0.56838241972993409]
    q41: [0.11176792055626501, 0.43266438188191664, 8.472023538437512e-17, 0, 5.3789980282437089e-17, 0.022492609687848164]
    q42: [0.022492609687848164, 0.11994367549362951, 0.79968028095815236, 1.7798853577801084, 0.040133948331257621, 0.11176792055626501]
properties:
  dtheta_plus: 0.88055766041206596
  step_length: 0.50000000000000011
  step_duration: 1.1677963917400065
  speed: 0.42815682899568175
  max_abs_torque: 37.498074611361879
  min_normal_force_mg: 0.8052360742441772
  max_friction_ratio: 0.49999943037709654
  swing_clearance_mid: 0.07443529292482487
  cost_of_transport: 0.10099275510258736
  torque_cost: 577.48069422579965
  zero_dynamics_eigenvalue: 0.64296872410436778
  impact_friction_ratio: 0.25210563539042991
  liftoff_velocity: 0.36935054874826245
provenance:
  command: rcbf gait library --clearance-floor 0.06 --descent-rate 0.1 --speed-min 0.3 --friction 0.5 --torso-max 0.6 --reach-r1 0.5 --touchdown-forward 0 --contact-pull-mass 200 --step-first 0.3 --step-spacing 0.05 --step-count 8 --max-seconds 60 --height-min -0.2 --height-max 0.2 --height-spacing 0.05 --out gaits/heights_grid_pull --loads 0,5,10,15,20 (load 5 kg) (step 0.5 m, degree 5, started from rabbit_0.45.yaml)
  rcbf_version: 0.1.0
  git: 36f80cc-dirty
  date: 2026-12-22T13:41:37Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 577.477
  max_constraint_violation: 8.32758e-06
  feasible: true
  evaluations: 4455
  seconds: 1.06483
  nlopt_status: 3
  settings.step_length: 0.5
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
  constraint.periodicity: -3.18345e-06
  constraint.eigenvalue: -0.257031
  constraint.phase_velocity: -1.5393
  constraint.torque_q31: -0.937506
  constraint.torque_q32: -0.993338
  constraint.torque_q41: -0.985
  constraint.torque_q42: -0.964448
  constraint.normal_force: -0.605235
  constraint.friction+: 6.69764e-07
  constraint.friction-: -0.24809
  constraint.torso: -0.585787
  constraint.contact_pull: 8.32758e-06
  constraint.reach: -0.4
  constraint.clearance: -2.05039e-06
  constraint.clearance_mid: -0.488706
  constraint.swing_descent: -3.8744
  constraint.touchdown_forward: -8.47255e-07
  constraint.impact_friction+: -0.729287
  constraint.impact_friction-: -0.240373
  constraint.liftoff: -0.287291
  constraint.speed_min: -0.427236
