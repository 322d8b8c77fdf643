format: rcbf-gait-1
model:
  file: models/rabbit.yaml
  load_mass: 5
  load_position: 0.23999999999999999
  rotor_inertia: false
  femur_length: 0.40000000000000002
  tibia_length: 0.40000000000000002
phase:
  theta_plus: -0.31078050434338433
  theta_minus: 0.2349696804567688
bezier:
  degree: 5
  coefficients:
    q31: [-1.0839318361523211, -1.7367752067313049, -0.72471459689742157, 0.30003600906905431, 0.32437393777367335, -0.18072961829418721]
    q32: [-0.18072961829418721, -0.93887773632876215, 0.98258894431478983, -1.5, -1.3402252060901976, -1.0839318361523211]
    q41: [0.98672666972821355, 1.143887878452748, 2.7776724969530669e-20, 0, 2.3650748074116167e-20, 0.27182260361225213]
    q42: [0.27182260361225213, 0.62514573227924142, 1.8, 1.8, 1.8, 0.98672666972821355]
properties:
  dtheta_plus: 0.41820675112648603
  step_length: 0.40000000000000002
  step_height: 0.10000000000000001
  step_duration: 1.3333311748416412
  speed: 0.30000048566141696
  max_abs_torque: 89.086452300973775
  min_normal_force_mg: 0.88404903845773142
  max_friction_ratio: 0.33013953566185489
  swing_clearance_mid: 0.2809379002471224
  cost_of_transport: 0.67879828844042556
  torque_cost: 5940.1622509753297
  zero_dynamics_eigenvalue: 0.52703456800227744
  impact_friction_ratio: 0.20525527477848912
  liftoff_velocity: 0.12492227441143061
provenance:
  command: rcbf gait library --clearance-floor 0.06 --descent-rate 0.1 --speed-min 0.3 --friction 0.5 --torso-max 0.6 --reach-r1 0.5 --touchdown-forward 0 --contact-pull-mass 200 --step-first 0.3 --step-spacing 0.05 --step-count 8 --max-seconds 60 --height-min -0.2 --height-max 0.2 --height-spacing 0.05 --out gaits/heights_grid_pull --loads 0,5,10,15,20 (load 5 kg) (step 0.4 m, height 0.1 m, degree 5, started from rabbit_0.40_+0.05.yaml)
  rcbf_version: 0.1.0
  git: 36f80cc-dirty
  date: 2026-12-22T13:41:52Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 5940.16
  max_constraint_violation: 1.65412e-07
  feasible: true
  evaluations: 4215
  seconds: 1.06303
  nlopt_status: 3
  settings.step_length: 0.4
  settings.step_height: 0.1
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
  constraint.periodicity: 8.08373e-08
  constraint.eigenvalue: -0.372965
  constraint.phase_velocity: -1.0509
  constraint.torque_q31: -0.888173
  constraint.torque_q32: -0.867324
  constraint.torque_q41: -0.647271
  constraint.torque_q42: -0.980125
  constraint.normal_force: -0.684049
  constraint.friction+: -0.359353
  constraint.friction-: -0.240188
  constraint.torso: -6.54524e-08
  constraint.contact_pull: -0.52243
  constraint.reach: -4.70738e-06
  constraint.clearance: 1.65412e-07
  constraint.corner_current_back: -4.66751
  constraint.corner_target_near: -2.60916
  constraint.clearance_mid: -4.61876
  constraint.swing_descent: -22.0715
  constraint.touchdown_forward: -8.44847
  constraint.impact_friction+: -0.288726
  constraint.impact_friction-: -0.690853
  constraint.liftoff: -0.228748
  constraint.speed_min: 1.40146e-07
