format: rcbf-gait-1
model:
  file: models/rabbit.yaml
  load_mass: 0
  rotor_inertia: false
  femur_length: 0.40000000000000002
  tibia_length: 0.40000000000000002
phase:
  theta_plus: -0.58970051369453258
  theta_minus: 0.0030740291780062545
bezier:
  degree: 5
  coefficients:
    q31: [-1.2563069679581231, -2.4671779363163173, -0.47868115502245678, 0.22795483688482779, 0.57846486664147445, -0.31903511221747533]
    q32: [-0.31903511221747533, -1.7293376898120885, -0.10190404218937525, -1.2851144747786054, -1.499999999998914, -1.2563069679581231]
    q41: [0.9309345923205864, 0.92950474141905759, 2.2824901419870453e-12, 0.58804566452332674, 0, 0.2419399665843687]
    q42: [0.2419399665843687, 0.57803070041038696, 1.8, 1.4489801548257739, 1.799999999999538, 0.9309345923205864]
properties:
  dtheta_plus: 0.46376367317171285
  step_length: 0.39999999999999991
  step_height: 0.20000000000000001
  step_duration: 89904.664067368023
  speed: 4.449157384095991e-06
  max_abs_torque: 1154159445.617862
  min_normal_force_mg: -3700129.6162761427
  max_friction_ratio: 29.678289153677543
  swing_clearance_mid: 0.17977838107066552
  cost_of_transport: 351140.76862082025
  torque_cost: 268657351548043.62
  zero_dynamics_eigenvalue: 6370730.4483281169
  impact_friction_ratio: 0.053414315630254498
  liftoff_velocity: 0.24950854989907517
provenance:
  command: rcbf gait library --clearance-floor 0.06 --descent-rate 0.1 --speed-min 0.3 --friction 0.5 --torso-max 0.6 --step-first 0.3 --step-spacing 0.05 --step-count 8 --max-seconds 60 --height-min -0.2 --height-max 0.2 --height-spacing 0.05 --out gaits/heights_grid/m0 (step 0.4 m, height 0.2 m, degree 5, started from rabbit_0.40_+0.10.yaml)
  rcbf_version: 0.1.0
  git: 5f7d850-dirty
  date: 2026-12-22T10:31:49Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 4.23299e+19
  max_constraint_violation: 1.80605e+14
  feasible: false
  evaluations: 563
  seconds: 0.173458
  nlopt_status: 3
  settings.step_length: 0.4
  settings.step_height: 0.2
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
  constraint.periodicity: -4.12044e+06
  constraint.eigenvalue: 6.37073e+06
  constraint.phase_velocity: 7.17577e+12
  constraint.torque_q31: 1.80605e+14
  constraint.torque_q32: 6.00282e+13
  constraint.torque_q41: 3.2326e+13
  constraint.torque_q42: 2.60704e+12
  constraint.normal_force: 8.73303e+06
  constraint.friction+: 3.24993e+06
  constraint.friction-: 9.65966e+06
  constraint.torso: 0.149027
  constraint.clearance: 0.211015
  constraint.corner_current_back: -3.27809
  constraint.corner_target_near: -4.26717
  constraint.clearance_mid: -2.59557
  constraint.swing_descent: -34.5635
  constraint.impact_friction+: -0.44595
  constraint.impact_friction-: -0.552627
  constraint.liftoff: -0.391636
  constraint.speed_min: 0.999997
