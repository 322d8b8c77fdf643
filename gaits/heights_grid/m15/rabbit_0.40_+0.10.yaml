format: rcbf-gait-1
model:
  file: models/rabbit.yaml
  load_mass: 15
  load_position: 0.23999999999999999
  rotor_inertia: false
  femur_length: 0.40000000000000002
  tibia_length: 0.40000000000000002
phase:
  theta_plus: -0.32079649540694621
  theta_minus: 0.22207674126828114
bezier:
  degree: 5
  coefficients:
    q31: [-1.1255764265301804, -1.6541438367258177, -0.73151140266740278, 0.12318340577041359, 0.15348902154248048, -0.21313128005880913]
    q32: [-0.21313128005880913, -0.81833559707911208, 1.4898447863928728, -1.4598825775904407, -1.4999970000014999, -1.1255764265301804]
    q41: [0.94335862869231168, 1.0846893121073387, 1.7708282553535216e-20, 0, 0, 0.20421480910002371]
    q42: [0.20421480910002371, 0.48271398384603159, 1.8, 1.2477903332227924, 1.8, 0.94335862869231168]
properties:
  dtheta_plus: 0.43283561485481126
  step_length: 0.39999999999999997
  step_height: 0.10000000000000001
  step_duration: 1.3333326635730454
  speed: 0.30000015069614044
  max_abs_torque: 110.90972347431357
  min_normal_force_mg: 1.1500642418127016
  max_friction_ratio: 0.34057913443975596
  swing_clearance_mid: 0.2755499500301769
  cost_of_transport: 0.74734307146024093
  torque_cost: 8727.2183319959586
  zero_dynamics_eigenvalue: 0.54800763582656209
  impact_friction_ratio: 0.17105314591078424
  liftoff_velocity: 0.11448347623468458
provenance:
  command: rcbf gait library --clearance-floor 0.06 --descent-rate 0.1 --speed-min 0.3 --friction 0.5 --torso-max 0.6 --reach-r1 0.5 --step-first 0.35 --step-spacing 0.05 --step-count 7 --max-seconds 60 --height-min -0.2 --height-max 0.2 --height-spacing 0.05 --out gaits/heights_grid/m15 --fallback gaits/heights_grid/m10 (step 0.4 m, height 0.1 m, degree 5, started from rabbit_0.40_+0.05.yaml)
  rcbf_version: 0.1.0
  git: 62c4aaf-dirty
  date: 2026-12-22T10:58:26Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 8727.21
  max_constraint_violation: 3.92987e-06
  feasible: true
  evaluations: 4072
  seconds: 0.65278
  nlopt_status: 3
  settings.step_length: 0.4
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
  constraint.periodicity: 2.78109e-07
  constraint.eigenvalue: -0.351992
  constraint.phase_velocity: -0.978183
  constraint.torque_q31: -0.815355
  constraint.torque_q32: -0.773346
  constraint.torque_q41: -0.453291
  constraint.torque_q42: -0.96793
  constraint.normal_force: -0.950064
  constraint.friction+: -0.428544
  constraint.friction-: -0.29057
  constraint.torso: -2.58592e-07
  constraint.reach: -1.06944e-05
  constraint.clearance: 3.45148e-07
  constraint.corner_current_back: -3.58911
  constraint.corner_target_near: -2.18791
  constraint.clearance_mid: -4.511
  constraint.swing_descent: -21.7156
  constraint.impact_friction+: -0.324238
  constraint.impact_friction-: -0.661446
  constraint.liftoff: -0.203166
  constraint.speed_min: 3.92987e-06
