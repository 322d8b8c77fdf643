format: rcbf-gait-1
model:
  file: models/rabbit.yaml
  load_mass: 0
  rotor_inertia: false
  femur_length: 0.40000000000000002
  tibia_length: 0.40000000000000002
phase:
  theta_plus: -0.21793823520888561
  theta_minus: 0.42344157468497623
bezier:
  degree: 5
  coefficients:
    q31: [-0.25754511474350722, -0.032415670248409884, 0.082106890240651764, 0.19150293387390754, 0.31529882070468718, 0.40783264354897325]
    q32: [0.40783264354897325, 0.38091922780826798, -0.10362345495707423, -0.69508503521464993, -0.58146128501096328, -0.25754511474350722]
    q41: [0.19426573200632152, 0.013465156827931951, 0, 2.5668592312712724e-17, 0, 0.14626983520908426]
    q42: [0.14626983520908426, 0.41255403235452259, 1.7667008889567251, 1.8, 1.1336259757385674, 0.19426573200632152]
properties:
  dtheta_plus: 1.2035196897991254
  step_length: 0.49999999999999989
  step_height: -0.050000000000000003
  step_duration: 0.67356655132351295
  speed: 0.74231714597100096
  max_abs_torque: 14.70927497279461
  min_normal_force_mg: 0.50429655704075604
  max_friction_ratio: 0.50001496927727906
  swing_clearance_mid: 0.21721786785734631
  cost_of_transport: 0.11670435856208246
  torque_cost: 69.037796777733789
  zero_dynamics_eigenvalue: 0.51180655716291545
  impact_friction_ratio: 0.40782731481191831
  liftoff_velocity: 0.64491474150840111
provenance:
  command: rcbf gait library --clearance-floor 0.06 --descent-rate 0.1 --speed-min 0.3 --friction 0.5 --torso-max 0.6 --reach-r1 0.5 --step-first 0.3 --step-spacing 0.05 --step-count 8 --max-seconds 60 --height-min -0.2 --height-max 0.2 --height-spacing 0.05 --out gaits/heights_grid --loads 0,5,10,15,20 (load 0 kg) (step 0.5 m, height -0.05 m, degree 5, started from rabbit_0.50.yaml)
  rcbf_version: 0.1.0
  git: 1323ce1-dirty
  date: 2026-12-22T11:15:03Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 69.0378
  max_constraint_violation: 7.5278e-06
  feasible: true
  evaluations: 612
  seconds: 0.0959225
  nlopt_status: 3
  settings.step_length: 0.5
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
  constraint.periodicity: 7.03094e-07
  constraint.eigenvalue: -0.388193
  constraint.phase_velocity: -11.1136
  constraint.torque_q31: -0.997892
  constraint.torque_q32: -0.997239
  constraint.torque_q41: -0.999248
  constraint.torque_q42: -0.990384
  constraint.normal_force: -0.304297
  constraint.friction+: 7.5278e-06
  constraint.friction-: -0.262127
  constraint.torso: -0.902456
  constraint.reach: -0.4
  constraint.clearance: 9.58893e-07
  constraint.corner_previous_front: -0.662501
  constraint.corner_current_front: -3.01916
  constraint.clearance_mid: -3.34436
  constraint.swing_descent: -2.89766
  constraint.impact_friction+: -0.840609
  constraint.impact_friction-: -0.0853479
  constraint.liftoff: -0.351966
  constraint.speed_min: -1.47439
