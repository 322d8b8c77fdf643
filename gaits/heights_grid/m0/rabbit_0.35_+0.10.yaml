format: rcbf-gait-1
model:
  file: models/rabbit.yaml
  load_mass: 0
  rotor_inertia: false
  femur_length: 0.40000000000000002
  tibia_length: 0.40000000000000002
phase:
  theta_plus: -0.30404449123638877
  theta_minus: 0.18116302673288542
bezier:
  degree: 5
  coefficients:
    q31: [-1.0970113581023631, -1.8922345093611006, -0.47318441380156695, 0.12856884392075418, 0.26024648408871809, -0.32810536054094974]
    q32: [-0.32810536054094974, -1.3405729175834642, -0.077870966192725488, -1.5, -1.5, -1.0970113581023631]
    q41: [1.0131491409900046, 1.2217975871326643, 4.2351647362715017e-21, 0, 0, 0.44575218180572651]
    q42: [0.44575218180572651, 1.0882917537018155, 1.8000018, 0.087585408828507821, 1.8, 1.0131491409900046]
properties:
  dtheta_plus: 0.3133935549923032
  step_length: 0.34999999999999987
  step_height: 0.10000000000000001
  step_duration: 1.1666679592756004
  speed: 0.29999966761521374
  max_abs_torque: 57.615880130583605
  min_normal_force_mg: 0.65010523901745865
  max_friction_ratio: 0.20615663160543427
  swing_clearance_mid: 0.12326272065639321
  cost_of_transport: 0.7407498734174095
  torque_cost: 5228.9540693375347
  zero_dynamics_eigenvalue: 0.46055152103402847
  impact_friction_ratio: 0.30801600571059012
  liftoff_velocity: 0.16524114414171395
provenance:
  command: rcbf gait library --clearance-floor 0.06 --descent-rate 0.1 --speed-min 0.3 --friction 0.5 --torso-max 0.6 --step-first 0.3 --step-spacing 0.05 --step-count 8 --max-seconds 60 --height-min -0.2 --height-max 0.2 --height-spacing 0.05 --out gaits/heights_grid/m0 (step 0.35 m, height 0.1 m, degree 5, started from rabbit_0.35_+0.05.yaml)
  rcbf_version: 0.1.0
  git: 5f7d850-dirty
  date: 2026-12-22T10:31:46Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 5228.94
  max_constraint_violation: 4.65026e-06
  feasible: true
  evaluations: 4579
  seconds: 1.28801
  nlopt_status: 3
  settings.step_length: 0.35
  settings.step_height: 0.1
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
  constraint.periodicity: 2.34107e-07
  constraint.eigenvalue: -0.439448
  constraint.phase_velocity: -1.45539
  constraint.torque_q31: -0.877897
  constraint.torque_q32: -0.975221
  constraint.torque_q41: -0.852463
  constraint.torque_q42: -0.9966
  constraint.normal_force: -0.450105
  constraint.friction+: -0.323879
  constraint.friction-: -0.326227
  constraint.torso: -2.14731e-08
  constraint.clearance: -1.15883e-07
  constraint.corner_current_back: -1.73919
  constraint.corner_target_near: -1.55893
  constraint.clearance_mid: -1.46525
  constraint.swing_descent: -29.603
  constraint.impact_friction+: -0.183478
  constraint.impact_friction-: -0.772214
  constraint.liftoff: -0.33712
  constraint.speed_min: 4.65026e-06
