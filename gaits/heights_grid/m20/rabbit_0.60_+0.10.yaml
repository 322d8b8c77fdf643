format: rcbf-gait-1
model:
  file: models/rabbit.yaml
  load_mass: 20
  load_position: 0.23999999999999999
  rotor_inertia: false
  femur_length: 0.40000000000000002
  tibia_length: 0.40000000000000002
phase:
  theta_plus: -0.46086046837910016
  theta_minus: 0.35598807356484358
bezier:
  degree: 5
  coefficients:
    q31: [-1.3177777208030126, -1.6917695163930817, -0.90652275520108105, 0.24946402657611266, -0.52302147238050534, -0.12775227934070937]
    q32: [-0.12775227934070937, 0.22203654423340363, 0.71746290081955499, -1.5, -1.5, -1.3177777208030126]
    q41: [0.88093065114741398, 1.2491527771094819, 0, 1.2646741672481073e-16, 1.0497442554026093, 0.13457685211069512]
    q42: [0.13457685211069512, -0.95030408544941536, 1.8, 1.8, 1.6790206755157495, 0.88093065114741398]
properties:
  dtheta_plus: 0.93583078220909433
  step_length: 0.59999999999999998
  step_height: 0.10000000000000001
  step_duration: 1.2279815499965783
  speed: 0.48860668957255249
  max_abs_torque: 133.59388013912661
  min_normal_force_mg: 0.51560880672727982
  max_friction_ratio: 0.43100403076183463
  swing_clearance_mid: 0.21692673947677907
  cost_of_transport: 0.65072833846796896
  torque_cost: 8237.0658791642854
  zero_dynamics_eigenvalue: 0.55250845251079483
  impact_friction_ratio: 0.35452543097101991
  liftoff_velocity: 0.078225832032704307
provenance:
  command: rcbf gait library --clearance-floor 0.06 --descent-rate 0.1 --speed-min 0.3 --friction 0.5 --torso-max 0.6 --reach-r1 0.5 --step-first 0.35 --step-spacing 0.05 --step-count 7 --max-seconds 60 --height-min -0.2 --height-max 0.2 --height-spacing 0.05 --out gaits/heights_grid/m20 --fallback gaits/heights_grid/m15 (step 0.6 m, height 0.1 m, degree 5, started from rabbit_0.60_+0.05.yaml)
  rcbf_version: 0.1.0
  git: 62c4aaf-dirty
  date: 2026-12-22T10:59:12Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 8237.06
  max_constraint_violation: 2.66784e-06
  feasible: true
  evaluations: 1244
  seconds: 0.207338
  nlopt_status: 3
  settings.step_length: 0.6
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
  constraint.periodicity: -2.66784e-06
  constraint.eigenvalue: -0.347492
  constraint.phase_velocity: -3.54151
  constraint.torque_q31: -0.627262
  constraint.torque_q32: -0.727385
  constraint.torque_q41: -0.20678
  constraint.torque_q42: -0.919027
  constraint.normal_force: -0.315606
  constraint.friction+: -0.20409
  constraint.friction-: -0.176207
  constraint.torso: 1.28641e-07
  constraint.reach: -0.4
  constraint.clearance: -2.18155e-07
  constraint.corner_current_back: -3.56511
  constraint.corner_target_near: -1.15189e-07
  constraint.clearance_mid: -3.33853
  constraint.swing_descent: -8.00641
  constraint.impact_friction+: -0.805408
  constraint.impact_friction-: -0.137113
  constraint.liftoff: -0.0687516
  constraint.speed_min: -0.628726
