format: rcbf-gait-1
model:
  file: models/rabbit.yaml
  load_mass: 20
  load_position: 0.23999999999999999
  rotor_inertia: false
  femur_length: 0.40000000000000002
  tibia_length: 0.40000000000000002
phase:
  theta_plus: -0.24783571683963657
  theta_minus: 0.14341338059754619
bezier:
  degree: 5
  coefficients:
    q31: [-0.80466971338950311, -0.83313079896812359, -0.30220835907813576, 0.089300382618352603, -0.15696733023464382, -0.20923823616318246]
    q32: [-0.20923823616318246, -0.50451666004291029, -0.39376880331300923, -1.4999999999999993, -1.4999999999999998, -0.80466971338950311]
    q41: [0.6361056084009582, 0.51703531967460803, 0, 1.1558867825698727e-15, 1.6600268167320026e-16, 0.2277408488226825]
    q42: [0.2277408488226825, 0.60997093115397916, 1.8, 1.2459843023398345, 1.7999999999999983, 0.6361056084009582]
properties:
  dtheta_plus: 0.45806543488684159
  step_length: 0.30000000000000004
  step_height: 0.050000000000000003
  step_duration: 0.99997081991403802
  speed: 0.3000087542812393
  max_abs_torque: 58.690563637699363
  min_normal_force_mg: 0.96015361503892738
  max_friction_ratio: 0.18286596815050013
  swing_clearance_mid: 0.17845833442245174
  cost_of_transport: 0.60955798818146634
  torque_cost: 3652.3297172269595
  zero_dynamics_eigenvalue: 0.61077594250213818
  impact_friction_ratio: 0.023802125041803842
  liftoff_velocity: 0.31184467147605849
provenance:
  command: rcbf gait library --clearance-floor 0.06 --descent-rate 0.1 --speed-min 0.3 --friction 0.5 --torso-max 0.6 --reach-r1 0.5 --touchdown-forward 0 --contact-pull-mass 200 --step-first 0.3 --step-spacing 0.05 --step-count 8 --max-seconds 60 --height-min -0.2 --height-max 0.2 --height-spacing 0.05 --out gaits/heights_grid_pull --loads 0,5,10,15,20 (load 20 kg) (step 0.3 m, height 0.05 m, degree 5, started from rabbit_0.30.yaml)
  rcbf_version: 0.1.0
  git: 36f80cc-dirty
  date: 2026-12-22T13:43:55Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 3652.31
  max_constraint_violation: 6.4867e-06
  feasible: true
  evaluations: 1411
  seconds: 0.239365
  nlopt_status: 3
  settings.step_length: 0.3
  settings.step_height: 0.05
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
  constraint.periodicity: 6.4867e-06
  constraint.eigenvalue: -0.289224
  constraint.phase_velocity: -1.06603
  constraint.torque_q31: -0.847614
  constraint.torque_q32: -0.953434
  constraint.torque_q41: -0.862582
  constraint.torque_q42: -0.969161
  constraint.normal_force: -0.760159
  constraint.friction+: -0.3045
  constraint.friction-: -0.616142
  constraint.torso: -0.514533
  constraint.contact_pull: -0.0942734
  constraint.reach: -6.24371e-07
  constraint.clearance: 5.29067e-07
  constraint.corner_current_back: -2.87863
  constraint.corner_target_near: -3.11705
  constraint.clearance_mid: -2.56917
  constraint.swing_descent: -22.5798
  constraint.touchdown_forward: -3.11412e-06
  constraint.impact_friction+: -0.476063
  constraint.impact_friction-: -0.523654
  constraint.liftoff: -0.415666
  constraint.speed_min: 3.08155e-06
