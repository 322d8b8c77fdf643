format: rcbf-gait-1
model:
  file: models/rabbit.yaml
  load_mass: 20
  load_position: 0.23999999999999999
  rotor_inertia: false
  femur_length: 0.40000000000000002
  tibia_length: 0.40000000000000002
phase:
  theta_plus: -0.14077237780932286
  theta_minus: 0.3110115652681183
bezier:
  degree: 5
  coefficients:
    q31: [-0.16063986899485447, 0.053496626053270185, 0.068663301874742649, 0.022409331430767114, 0.13427700113357485, 0.1199174522128994]
    q32: [0.1199174522128994, -0.0099855957222401703, -0.42257319257637849, -0.90964184260613068, -0.47674059687917475, -0.16063986899485447]
    q41: [0.13085582852235073, -0.078154900885113843, 0, 0, 0.16837244352620276, 0.47330907226172531]
    q42: [0.47330907226172531, 0.91836970847759702, 1.7723988124687848, 1.8, 0.93828064654620447, 0.13085582852235073]
properties:
  dtheta_plus: 0.86958894069807324
  step_length: 0.35000000000000003
  step_height: -0.050000000000000003
  step_duration: 0.59102858540826486
  speed: 0.5921879391979501
  max_abs_torque: 15.832019289829917
  min_normal_force_mg: 0.19999331718680957
  max_friction_ratio: 0.34223083903297019
  swing_clearance_mid: 0.20780191457640348
  cost_of_transport: 0.16353942799861815
  torque_cost: 78.517996728515257
  zero_dynamics_eigenvalue: 0.47994788268039446
  impact_friction_ratio: 0.21423461211263706
  liftoff_velocity: 0.69990953463891692
provenance:
  command: rcbf gait library --clearance-floor 0.06 --descent-rate 0.1 --speed-min 0.3 --friction 0.5 --torso-max 0.6 --reach-r1 0.5 --step-first 0.3 --step-spacing 0.05 --step-count 8 --max-seconds 60 --height-min -0.2 --height-max 0.2 --height-spacing 0.05 --out gaits/heights_grid --loads 0,5,10,15,20 (load 20 kg) (step 0.35 m, height -0.05 m, degree 5, started from rabbit_0.35.yaml)
  rcbf_version: 0.1.0
  git: 1323ce1-dirty
  date: 2026-12-22T11:15:18Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 78.518
  max_constraint_violation: 6.36579e-06
  feasible: true
  evaluations: 4267
  seconds: 0.693513
  nlopt_status: 3
  settings.step_length: 0.35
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
  constraint.periodicity: 3.29153e-07
  constraint.eigenvalue: -0.420052
  constraint.phase_velocity: -6.7219
  constraint.torque_q31: -0.998959
  constraint.torque_q32: -0.98886
  constraint.torque_q41: -0.998487
  constraint.torque_q42: -0.995343
  constraint.normal_force: 6.36579e-06
  constraint.friction+: -0.032778
  constraint.friction-: -0.167216
  constraint.torso: -0.917383
  constraint.reach: -0.4
  constraint.clearance: 2.79723e-07
  constraint.corner_previous_front: -0.485703
  constraint.corner_current_front: -2.95022
  constraint.clearance_mid: -3.15604
  constraint.swing_descent: -5.02891
  constraint.impact_friction+: -0.698388
  constraint.impact_friction-: -0.279425
  constraint.liftoff: -0.459357
  constraint.speed_min: -0.973959
