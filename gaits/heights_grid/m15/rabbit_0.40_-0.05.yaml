format: rcbf-gait-1
model:
  file: models/rabbit.yaml
  load_mass: 15
  load_position: 0.23999999999999999
  rotor_inertia: false
  femur_length: 0.40000000000000002
  tibia_length: 0.40000000000000002
phase:
  theta_plus: -0.1636684656323347
  theta_minus: 0.35098670617615402
bezier:
  degree: 5
  coefficients:
    q31: [-0.18223664543584234, 0.045600157705862704, 0.086379412177907886, 0.047095841863551417, 0.20045604874697395, 0.21050301647208486]
    q32: [0.21050301647208486, 0.095506461869845655, -0.33417736147851845, -0.89837182223288259, -0.51330442433653523, -0.18223664543584234]
    q41: [0.14134388277244447, -0.068293255961017596, 1.3799384320634231e-17, 2.0391603521098035e-17, 0.096398256433146812, 0.38517490257356746]
    q42: [0.38517490257356746, 0.82104356283022517, 1.8, 1.8, 1.0016139183784607, 0.14134388277244447]
properties:
  dtheta_plus: 0.9820874581629373
  step_length: 0.40000000000000002
  step_height: -0.050000000000000003
  step_duration: 0.6114928833954496
  speed: 0.65413680332453172
  max_abs_torque: 12.814822585958751
  min_normal_force_mg: 0.20000034082697618
  max_friction_ratio: 0.50004218404742884
  swing_clearance_mid: 0.21263183741497865
  cost_of_transport: 0.14522934650840696
  torque_cost: 68.072887971320128
  zero_dynamics_eigenvalue: 0.48565643170117967
  impact_friction_ratio: 0.25937830048589178
  liftoff_velocity: 0.69583004954416938
provenance:
  command: rcbf gait library --clearance-floor 0.06 --descent-rate 0.1 --speed-min 0.3 --friction 0.5 --torso-max 0.6 --reach-r1 0.5 --step-first 0.35 --step-spacing 0.05 --step-count 7 --max-seconds 60 --height-min -0.2 --height-max 0.2 --height-spacing 0.05 --out gaits/heights_grid/m15 --fallback gaits/heights_grid/m10 (step 0.4 m, height -0.05 m, degree 5, started from rabbit_0.40.yaml)
  rcbf_version: 0.1.0
  git: 62c4aaf-dirty
  date: 2026-12-22T10:58:27Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 68.0729
  max_constraint_violation: 8.37198e-06
  feasible: true
  evaluations: 799
  seconds: 0.142997
  nlopt_status: 3
  settings.step_length: 0.4
  settings.step_height: -0.05
  settings.stone_width: 0.05
  settings.corner_clearance: 0.02
  settings.speed: free
  settings.reach_R1: 0.5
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
  constraint.periodicity: 4.0023e-07
  constraint.eigenvalue: -0.414344
  constraint.phase_velocity: -8.46146
  constraint.torque_q31: -0.998604
  constraint.torque_q32: -0.992701
  constraint.torque_q41: -0.99902
  constraint.torque_q42: -0.994006
  constraint.normal_force: -6.92717e-07
  constraint.friction+: 8.37198e-06
  constraint.friction-: -0.200009
  constraint.torso: -0.905325
  constraint.reach: -0.4
  constraint.clearance: 7.16824e-07
  constraint.corner_previous_front: -0.486384
  constraint.corner_current_front: -3.06467
  constraint.clearance_mid: -3.25264
  constraint.swing_descent: -4.14375
  constraint.impact_friction+: -0.735055
  constraint.impact_friction-: -0.232914
  constraint.liftoff: -0.420439
  constraint.speed_min: -1.18045
