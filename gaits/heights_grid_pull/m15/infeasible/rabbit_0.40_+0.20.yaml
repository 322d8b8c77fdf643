format: rcbf-gait-1
model:
  file: models/rabbit.yaml
  load_mass: 15
  load_position: 0.23999999999999999
  rotor_inertia: false
  femur_length: 0.40000000000000002
  tibia_length: 0.40000000000000002
phase:
  theta_plus: -0.55733850213499014
  theta_minus: 0.035049343942884517
bezier:
  degree: 5
  coefficients:
    q31: [-1.3112577101264162, -2.1141130882068913, -0.52834101276137357, 0.14735316307487187, 0.26115266789525049, -0.3022254915150433]
    q32: [-0.3022254915150433, -1.1448416523965261, 1.4999999956191972, -1.3555228803383581, -1.5, -1.3112577101264162]
    q41: [0.99295576306417754, 1.1515244981541397, 0, 0, 0, 0.15966701799718114]
    q42: [0.15966701799718114, 0.37859492561249419, 1.8, 1.8, 1.8, 0.99295576306417754]
properties:
  dtheta_plus: 0
  step_length: 0.40000000000000013
  step_height: 0.20000000000000001
  step_duration: 592387.84607787535
  speed: 6.7523329968423437e-07
  max_abs_torque: 161.70209722923278
  min_normal_force_mg: 0.3436017669731708
  max_friction_ratio: 1.64578270903209
  swing_clearance_mid: 0.23474788437090285
  cost_of_transport: 1.919503121499696
  torque_cost: 12722755748.570007
  zero_dynamics_eigenvalue: 0.50936952275479386
  impact_friction_ratio: 0.01480979583703756
  liftoff_velocity: 0
provenance:
  command: rcbf gait library --clearance-floor 0.06 --descent-rate 0.1 --speed-min 0.3 --friction 0.5 --torso-max 0.6 --reach-r1 0.5 --touchdown-forward 0 --contact-pull-mass 200 --step-first 0.3 --step-spacing 0.05 --step-count 8 --max-seconds 60 --height-min -0.2 --height-max 0.2 --height-spacing 0.05 --out gaits/heights_grid_pull --loads 0,5,10,15,20 (load 15 kg) (step 0.4 m, height 0.2 m, degree 5, started from rabbit_0.40_+0.10.yaml)
  rcbf_version: 0.1.0
  git: 36f80cc-dirty
  date: 2026-12-22T13:42:44Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 1.13758e+10
  max_constraint_violation: 246.036
  feasible: false
  evaluations: 1035
  seconds: 0.217032
  nlopt_status: "stopped: nlopt roundoff-limited"
  settings.step_length: 0.4
  settings.step_height: 0.2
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
  constraint.periodicity: -1.43477
  constraint.eigenvalue: -0.39063
  constraint.phase_velocity: 246.036
  constraint.torque_q31: 0.112613
  constraint.torque_q32: -0.454435
  constraint.torque_q41: -0.641511
  constraint.torque_q42: -0.978803
  constraint.normal_force: -0.146509
  constraint.friction+: -0.447993
  constraint.friction-: 0.490105
  constraint.torso: -0.056455
  constraint.contact_pull: -0.346509
  constraint.reach: -0.314634
  constraint.clearance: 0.271413
  constraint.corner_current_back: -4.61635
  constraint.corner_target_near: -1.67515
  constraint.clearance_mid: -3.69496
  constraint.swing_descent: -22.8842
  constraint.touchdown_forward: -4.69227
  constraint.impact_friction+: -0.514753
  constraint.impact_friction-: -0.485137
  constraint.liftoff: -0.191164
  constraint.speed_min: 0.999997
