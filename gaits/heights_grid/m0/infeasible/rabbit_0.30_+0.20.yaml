format: rcbf-gait-1
model:
  file: models/rabbit.yaml
  load_mass: 0
  rotor_inertia: false
  femur_length: 0.40000000000000002
  tibia_length: 0.40000000000000002
phase:
  theta_plus: -0.52479294951662736
  theta_minus: -0.039927095719057892
bezier:
  degree: 5
  coefficients:
    q31: [-1.069270148596517, -1.7565795233076757, -0.33418015304013327, 0.27049559155944519, 0.30704278690729603, -0.24961504338274307]
    q32: [-0.24961504338274307, -1.107615170102475, -1.0484347303632855, -0.74577025652323092, -1.5, -1.069270148596517]
    q41: [1.2000012, 1.5528028446108795, 5.3060854321440587e-14, 0, 0, 0.53042269716759072]
    q42: [0.53042269716759072, 1.2641508972445086, 1.7999999999999963, 1.7999999999999752, 1.8, 1.2000012]
properties:
  dtheta_plus: 0
  step_length: 0.29999999999999977
  step_height: 0.20000000000000001
  step_duration: 484865.85379757156
  speed: 6.1872783502970266e-07
  max_abs_torque: 97.665135120442301
  min_normal_force_mg: -0.055166808608137184
  max_friction_ratio: 68.536745689301483
  swing_clearance_mid: 0.2473885761304131
  cost_of_transport: 1.4849403616511383
  torque_cost: 5586907459.3660107
  zero_dynamics_eigenvalue: 0.39974621355645301
  impact_friction_ratio: 0.17559498035749219
  liftoff_velocity: 0
provenance:
  command: rcbf gait library --clearance-floor 0.06 --descent-rate 0.1 --speed-min 0.3 --friction 0.5 --torso-max 0.6 --reach-r1 0.5 --step-first 0.3 --step-spacing 0.05 --step-count 8 --max-seconds 60 --height-min -0.2 --height-max 0.2 --height-spacing 0.05 --out gaits/heights_grid --loads 0,5,10,15,20 (load 0 kg) (step 0.3 m, height 0.2 m, degree 5, started from rabbit_0.30_+0.10.yaml)
  rcbf_version: 0.1.0
  git: 1323ce1-dirty
  date: 2026-12-22T11:14:54Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 5.25041e+09
  max_constraint_violation: 211.471
  feasible: false
  evaluations: 624
  seconds: 0.122216
  nlopt_status: "stopped: nlopt roundoff-limited"
  settings.step_length: 0.3
  settings.step_height: 0.2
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
  constraint.periodicity: -2.06095
  constraint.eigenvalue: -0.500254
  constraint.phase_velocity: 211.471
  constraint.torque_q31: -0.586399
  constraint.torque_q32: -0.86459
  constraint.torque_q41: -0.819884
  constraint.torque_q42: -0.994531
  constraint.normal_force: 0.255167
  constraint.friction+: -0.175525
  constraint.friction-: 0.300913
  constraint.torso: -0.478574
  constraint.reach: 0.0122456
  constraint.clearance: 0.216273
  constraint.corner_current_back: -4.84179
  constraint.corner_target_near: -2.54198
  constraint.clearance_mid: -3.94777
  constraint.swing_descent: -34.2263
  constraint.impact_friction+: -0.319516
  constraint.impact_friction-: -0.665414
  constraint.liftoff: -0.250227
  constraint.speed_min: 0.999998
