format: rcbf-gait-1
model:
  file: models/rabbit.yaml
  load_mass: 20
  load_position: 0.23999999999999999
  rotor_inertia: false
  femur_length: 0.40000000000000002
  tibia_length: 0.40000000000000002
phase:
  theta_plus: -0.18279002793192534
  theta_minus: 0.47975590100443011
bezier:
  degree: 5
  coefficients:
    q31: [0.0043306841717246081, -0.36981810220258982, 0.4513250255729207, 0.089698669930399433, 0.31584202383118809, 0.11584738896904928]
    q32: [0.11584738896904928, -0.62655662930871681, -0.89427339695113695, -0.98677088167185567, -0.1437767811161639, 0.0043306841717246081]
    q41: [0.09794155172193815, -0.2530696371143249, 0.12252938837424274, 0.70628915435406592, 0.88922908159942171, 1.2]
    q42: [1.2, 1.5694378169243857, 1.5047972863648693, 1.7999999999999996, 0.62848966989231903, 0.09794155172193815]
properties:
  dtheta_plus: 0.3458758025516363
  step_length: 0.45000000000000007
  step_height: -0.20000000000000001
  step_duration: 1.4394821822039947
  speed: 0.31261241407726492
  max_abs_torque: 112.90967060379045
  min_normal_force_mg: 1.1374688162227455
  max_friction_ratio: 0.17530811989247019
  swing_clearance_mid: 0.18149999734863526
  cost_of_transport: 0.67385643393223293
  torque_cost: 6812.6914685213178
  zero_dynamics_eigenvalue: 0.38945118061216694
  impact_friction_ratio: 0.13578894888844426
  liftoff_velocity: 0.36010497608954151
provenance:
  command: rcbf gait library --clearance-floor 0.06 --descent-rate 0.1 --speed-min 0.3 --friction 0.5 --torso-max 0.6 --reach-r1 0.5 --touchdown-forward 0 --contact-pull-mass 200 --step-first 0.3 --step-spacing 0.05 --step-count 8 --max-seconds 60 --height-min -0.2 --height-max 0.2 --height-spacing 0.05 --out gaits/heights_grid_pull --loads 0,5,10,15,20 (load 20 kg) (step 0.45 m, height -0.2 m, degree 5, started from rabbit_0.45_-0.15.yaml)
  rcbf_version: 0.1.0
  git: 36f80cc-dirty
  date: 2026-12-22T13:44:08Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 6812.67
  max_constraint_violation: 8.58371e-06
  feasible: true
  evaluations: 4165
  seconds: 0.688055
  nlopt_status: 3
  settings.step_length: 0.45
  settings.step_height: -0.2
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
  constraint.periodicity: -7.04849e-06
  constraint.eigenvalue: -0.510549
  constraint.phase_velocity: -0.000292319
  constraint.torque_q31: -0.785058
  constraint.torque_q32: -0.9915
  constraint.torque_q41: -0.434223
  constraint.torque_q42: -0.998043
  constraint.normal_force: -0.937594
  constraint.friction+: -0.39057
  constraint.friction-: -0.560513
  constraint.torso: -0.479026
  constraint.contact_pull: 8.58371e-06
  constraint.reach: -0.4
  constraint.clearance: -1.32369e-10
  constraint.corner_previous_front: -6.39651e-09
  constraint.corner_current_front: -3.80676
  constraint.clearance_mid: -2.63
  constraint.swing_descent: -8.17459
  constraint.touchdown_forward: 4.34131e-10
  constraint.impact_friction+: -0.630007
  constraint.impact_friction-: -0.360899
  constraint.liftoff: -0.249944
  constraint.speed_min: -0.0421018
