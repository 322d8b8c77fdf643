format: rcbf-gait-1
model:
  file: models/rabbit.yaml
  load_mass: 5
  load_position: 0.23999999999999999
  rotor_inertia: false
  femur_length: 0.40000000000000002
  tibia_length: 0.40000000000000002
phase:
  theta_plus: -0.50968518113643613
  theta_minus: -0.028518808651315591
bezier:
  degree: 5
  coefficients:
    q31: [-1.1512515588772747, -1.9087569649250682, -0.29402011623048802, -0.033258576583940429, 0.31070746591858356, -0.3122189928683215]
    q32: [-0.3122189928683215, -1.2220956501135056, -0.20363907773983725, -1.039227181972096, -1.5, -1.1512515588772747]
    q41: [1.2000012, 1.5039327911557967, 6.4405096087774771e-11, 4.3286628506073362e-11, 2.6750176542376298e-10, 0.48426881295233465]
    q42: [0.48426881295233465, 1.1206920998926519, 1.7999999998870917, 1.7999999999644856, 1.8, 1.2000012]
properties:
  dtheta_plus: 0
  step_length: 0.29999999999999971
  step_height: 0.20000000000000001
  step_duration: 481166.37248512119
  speed: 6.2348496726935429e-07
  max_abs_torque: 82.302370377202521
  min_normal_force_mg: 0.081555335062782272
  max_friction_ratio: 2.3032540217972159
  swing_clearance_mid: 0.21662536539863397
  cost_of_transport: 1.3780390579064907
  torque_cost: 4837469517.3459387
  zero_dynamics_eigenvalue: 0.45663739424566335
  impact_friction_ratio: 0.19753199016011672
  liftoff_velocity: 0
provenance:
  command: rcbf gait library --clearance-floor 0.06 --descent-rate 0.1 --speed-min 0.3 --friction 0.5 --torso-max 0.6 --reach-r1 0.5 --touchdown-forward 0 --contact-pull-mass 200 --step-first 0.3 --step-spacing 0.05 --step-count 8 --max-seconds 60 --height-min -0.2 --height-max 0.2 --height-spacing 0.05 --out gaits/heights_grid_pull --loads 0,5,10,15,20 (load 5 kg) (step 0.3 m, height 0.2 m, degree 5, started from rabbit_0.30_+0.10.yaml)
  rcbf_version: 0.1.0
  git: 36f80cc-dirty
  date: 2026-12-22T13:41:44Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 4.4287e+09
  max_constraint_violation: 165.439
  feasible: false
  evaluations: 883
  seconds: 0.255607
  nlopt_status: 3
  settings.step_length: 0.3
  settings.step_height: 0.2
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
  constraint.periodicity: -2.28513
  constraint.eigenvalue: -0.443363
  constraint.phase_velocity: 165.439
  constraint.torque_q31: -0.699889
  constraint.torque_q32: -0.89051
  constraint.torque_q41: -0.760215
  constraint.torque_q42: -0.992448
  constraint.normal_force: 0.109503
  constraint.friction+: -0.179871
  constraint.friction-: 0.204112
  constraint.torso: -0.494478
  constraint.contact_pull: -0.0904972
  constraint.reach: 0.0186741
  constraint.clearance: 0.249578
  constraint.corner_current_back: -4.96499
  constraint.corner_target_near: -2.27599
  constraint.clearance_mid: -3.33251
  constraint.swing_descent: -33.4956
  constraint.touchdown_forward: -16.7173
  constraint.impact_friction+: -0.296734
  constraint.impact_friction-: -0.684309
  constraint.liftoff: -0.219968
  constraint.speed_min: 0.999998
