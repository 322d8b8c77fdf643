format: rcbf-gait-1
model:
  file: models/rabbit.yaml
  load_mass: 0
  rotor_inertia: false
  femur_length: 0.40000000000000002
  tibia_length: 0.40000000000000002
phase:
  theta_plus: -0.4763268749419266
  theta_minus: 0.2972334765620695
bezier:
  degree: 5
  coefficients:
    q31: [-1.2690668585219154, -2.2862007186135878, -0.15255142395787549, -0.3424942140606016, 0.60383778735787641, -0.035059588770614714]
    q32: [-0.035059588770614714, -1.0310257779936238, 0.83969509795586195, -1.4999394978737361, -1.5, -1.2690668585219154]
    q41: [1.0622221643381251, 1.3404697040452638, 6.5534155812043033e-10, 0.13813327736614792, 3.3923636198426234e-10, 0.14132832784351601]
    q42: [0.14132832784351601, 0.36171912404312956, 1.8, 1.8, 1.8, 1.0622221643381251]
properties:
  dtheta_plus: 0.2846725546746382
  step_length: 0.54999999999999982
  step_height: 0.14999999999999999
  step_duration: 709097.61651496124
  speed: 7.7563368877632576e-07
  max_abs_torque: 47.217199085781068
  min_normal_force_mg: 0.72638399721072699
  max_friction_ratio: 0.29761981080470817
  swing_clearance_mid: 0.23499840926362398
  cost_of_transport: 0.53043836917353182
  torque_cost: 1570206248.3849151
  zero_dynamics_eigenvalue: 0.40977893719181535
  impact_friction_ratio: 0.16007681317653374
  liftoff_velocity: 0.072003903666699606
provenance:
  command: rcbf gait library --clearance-floor 0.06 --descent-rate 0.1 --speed-min 0.3 --friction 0.5 --torso-max 0.6 --reach-r1 0.5 --touchdown-forward 0 --contact-pull-mass 200 --step-first 0.3 --step-spacing 0.05 --step-count 8 --max-seconds 60 --height-min -0.2 --height-max 0.2 --height-spacing 0.05 --out gaits/heights_grid_pull --loads 0,5,10,15,20 (load 0 kg) (step 0.55 m, height 0.15 m, degree 5, started from rabbit_0.55_+0.10.yaml)
  rcbf_version: 0.1.0
  git: 36f80cc-dirty
  date: 2026-12-22T13:43:37Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 3.8491e+08
  max_constraint_violation: 8.65905
  feasible: false
  evaluations: 1899
  seconds: 0.511923
  nlopt_status: "stopped: nlopt roundoff-limited"
  settings.step_length: 0.55
  settings.step_height: 0.15
  settings.stone_width: 0.05
  settings.corner_clearance: 0.02
  settings.speed: free
  settings.reach_R1: 0.5
  settings.speed_min: 0.3
  settings.contact_pull_mass: 200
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
  constraint.periodicity: -0.47743
  constraint.eigenvalue: -0.490221
  constraint.phase_velocity: 8.65905
  constraint.torque_q31: -0.759269
  constraint.torque_q32: -0.922464
  constraint.torque_q41: -0.765873
  constraint.torque_q42: -0.986824
  constraint.normal_force: -0.518779
  constraint.friction+: -0.341642
  constraint.friction-: -0.131306
  constraint.torso: 0.0484713
  constraint.contact_pull: 0.00778922
  constraint.reach: 1.86103e-09
  constraint.clearance: 0.0871276
  constraint.corner_current_back: -4.46407
  constraint.corner_target_near: -2.51204
  constraint.clearance_mid: -3.69997
  constraint.swing_descent: -22.1288
  constraint.touchdown_forward: -11.1945
  constraint.impact_friction+: -0.33565
  constraint.impact_friction-: -0.651779
  constraint.liftoff: -0.189512
  constraint.speed_min: 0.999992
