format: rcbf-gait-1
model:
  file: models/rabbit.yaml
  load_mass: 15
  load_position: 0.23999999999999999
  rotor_inertia: false
  femur_length: 0.40000000000000002
  tibia_length: 0.40000000000000002
phase:
  theta_plus: -0.29449626031103854
  theta_minus: 0.18591978435511591
bezier:
  degree: 5
  coefficients:
    q31: [-1.1363336276276583, -1.7173348132663335, -0.60636803066942424, -0.13369024743497601, 0.08416285646113178, -0.33849040542578518]
    q32: [-0.33849040542578518, -1.059543018233543, 1.5, -1.4990886667101291, -1.4999970000014999, -1.1363336276276583]
    q41: [0.98837567517782066, 1.2010155690622084, 1.6056568306389331e-19, 0, 1.3139598594282334e-19, 0.35352132010638321]
    q42: [0.35352132010638321, 0.85164338374465165, 1.8, 1.1379941098445165, 1.8, 0.98837567517782066]
properties:
  dtheta_plus: 0.3436760653933571
  step_length: 0.35000000000000009
  step_height: 0.10000000000000001
  step_duration: 1.1666663505051971
  speed: 0.30000008129868572
  max_abs_torque: 106.34007426856392
  min_normal_force_mg: 1.066236866374628
  max_friction_ratio: 0.28308841500279863
  swing_clearance_mid: 0.28487577618541088
  cost_of_transport: 0.96509355685861031
  torque_cost: 11199.901416793549
  zero_dynamics_eigenvalue: 0.52005676300861026
  impact_friction_ratio: 0.21356220849416868
  liftoff_velocity: 0.10675670525136832
provenance:
  command: rcbf gait library --clearance-floor 0.06 --descent-rate 0.1 --speed-min 0.3 --friction 0.5 --torso-max 0.6 --reach-r1 0.5 --step-first 0.3 --step-spacing 0.05 --step-count 8 --max-seconds 60 --height-min -0.2 --height-max 0.2 --height-spacing 0.05 --out gaits/heights_grid --loads 0,5,10,15,20 (load 15 kg) (step 0.35 m, height 0.1 m, degree 5, started from rabbit_0.35_+0.05.yaml)
  rcbf_version: 0.1.0
  git: 1323ce1-dirty
  date: 2026-12-22T11:14:37Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 11199.9
  max_constraint_violation: 1.58876e-06
  feasible: true
  evaluations: 4951
  seconds: 0.806094
  nlopt_status: 3
  settings.step_length: 0.35
  settings.step_height: 0.1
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
  constraint.periodicity: 2.45047e-07
  constraint.eigenvalue: -0.379943
  constraint.phase_velocity: -1.77211
  constraint.torque_q31: -0.806359
  constraint.torque_q32: -0.861593
  constraint.torque_q41: -0.497413
  constraint.torque_q42: -0.979198
  constraint.normal_force: -0.866237
  constraint.friction+: -0.439542
  constraint.friction-: -0.389638
  constraint.torso: -2.38902e-07
  constraint.reach: -1.07364e-05
  constraint.clearance: 3.58774e-07
  constraint.corner_current_back: -3.52702
  constraint.corner_target_near: -1.97414
  constraint.clearance_mid: -4.69752
  constraint.swing_descent: -24.7146
  constraint.impact_friction+: -0.280121
  constraint.impact_friction-: -0.697826
  constraint.liftoff: -0.21577
  constraint.speed_min: 1.58876e-06
