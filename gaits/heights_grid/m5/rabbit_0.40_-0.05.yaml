format: rcbf-gait-1
model:
  file: models/rabbit.yaml
  load_mass: 5
  load_position: 0.23999999999999999
  rotor_inertia: false
  femur_length: 0.40000000000000002
  tibia_length: 0.40000000000000002
phase:
  theta_plus: -0.16298655229572917
  theta_minus: 0.35187154869940634
bezier:
  degree: 5
  coefficients:
    q31: [-0.17564316726411738, 0.04438374974004114, 0.11357989931628551, 0.10262690210847068, 0.23148069700131116, 0.22404737885774387]
    q32: [0.22404737885774387, 0.10941035449773349, -0.29289262742256406, -0.81692472238622649, -0.46608310070266751, -0.17564316726411738]
    q41: [0.15644658767492961, -0.050505533608333875, 0, 2.0965335993964815e-17, 0.095712626715250229, 0.38678169742147805]
    q42: [0.38678169742147805, 0.80761101032576144, 1.8, 1.8, 0.96663908313632163, 0.15644658767492961]
properties:
  dtheta_plus: 0.986333005859653
  step_length: 0.40000000000000002
  step_height: -0.050000000000000003
  step_duration: 0.60521271491375073
  speed: 0.66092464705901677
  max_abs_torque: 9.0302560973432904
  min_normal_force_mg: 0.20000040896235086
  max_friction_ratio: 0.50004070168851167
  swing_clearance_mid: 0.21291572988985935
  cost_of_transport: 0.12032434188891075
  torque_cost: 56.207133100078956
  zero_dynamics_eigenvalue: 0.48149565891255358
  impact_friction_ratio: 0.29108007636561278
  liftoff_velocity: 0.69272965422570754
provenance:
  command: rcbf gait library --clearance-floor 0.06 --descent-rate 0.1 --speed-min 0.3 --friction 0.5 --torso-max 0.6 --reach-r1 0.5 --step-first 0.3 --step-spacing 0.05 --step-count 8 --max-seconds 60 --height-min -0.2 --height-max 0.2 --height-spacing 0.05 --out gaits/heights_grid --loads 0,5,10,15,20 (load 5 kg) (step 0.4 m, height -0.05 m, degree 5, started from rabbit_0.40.yaml)
  rcbf_version: 0.1.0
  git: 1323ce1-dirty
  date: 2026-12-22T11:14:19Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 56.2072
  max_constraint_violation: 8.09376e-06
  feasible: true
  evaluations: 698
  seconds: 0.112765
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
  constraint.periodicity: 4.4488e-07
  constraint.eigenvalue: -0.418504
  constraint.phase_velocity: -9.00957
  constraint.torque_q31: -0.998342
  constraint.torque_q32: -0.996376
  constraint.torque_q41: -0.999218
  constraint.torque_q42: -0.997119
  constraint.normal_force: -6.92361e-07
  constraint.friction+: 8.09376e-06
  constraint.friction-: -0.200009
  constraint.torso: -0.884233
  constraint.reach: -0.4
  constraint.clearance: 7.118e-07
  constraint.corner_previous_front: -0.516765
  constraint.corner_current_front: -2.96282
  constraint.clearance_mid: -3.25831
  constraint.swing_descent: -4.28997
  constraint.impact_friction+: -0.759557
  constraint.impact_friction-: -0.200595
  constraint.liftoff: -0.429937
  constraint.speed_min: -1.20308
