format: rcbf-gait-1
model:
  file: models/rabbit.yaml
  load_mass: 0
  rotor_inertia: false
  femur_length: 0.40000000000000002
  tibia_length: 0.40000000000000002
phase:
  theta_plus: -0.58980390750601619
  theta_minus: 0.27802176387732624
bezier:
  degree: 5
  coefficients:
    q31: [-1.42758851444503, -2.5883132919852634, -0.28018362621669612, -0.085666929186699076, 0.56116083650497561, -0.054511298463463892]
    q32: [-0.054511298463463892, -1.0601736912700583, 0.87608769444145318, -1.4999999998901725, -1.4999999999496441, -1.42758851444503]
    q41: [1.089045591320891, 1.5271578009151434, 3.315428834249623e-10, 0.25358736595181147, 2.3217096231653578e-09, 0.078542502124443636]
    q42: [0.078542502124443636, 0.23037249036869878, 1.8, 1.8, 1.5411220669431644, 1.089045591320891]
properties:
  dtheta_plus: 0
  step_length: 0.60000000000000009
  step_height: 0.20000000000000001
  step_duration: 867825.67138334259
  speed: 6.9138309661153539e-07
  max_abs_torque: 50.549719767447101
  min_normal_force_mg: 0.5625474819049685
  max_friction_ratio: 0.53505612863703789
  swing_clearance_mid: 0.19082031895372115
  cost_of_transport: 0.67882681854898086
  torque_cost: 2694562775.2132912
  zero_dynamics_eigenvalue: 0.3607671343586677
  impact_friction_ratio: 0.089498718331800273
  liftoff_velocity: 0
provenance:
  command: rcbf gait library --clearance-floor 0.06 --descent-rate 0.1 --speed-min 0.3 --friction 0.5 --torso-max 0.6 --reach-r1 0.5 --touchdown-forward 0 --contact-pull-mass 200 --step-first 0.3 --step-spacing 0.05 --step-count 8 --max-seconds 60 --height-min -0.2 --height-max 0.2 --height-spacing 0.05 --out gaits/heights_grid_pull --loads 0,5,10,15,20 (load 0 kg) (step 0.6 m, height 0.2 m, degree 5, started from rabbit_0.60_+0.10.yaml)
  rcbf_version: 0.1.0
  git: 36f80cc-dirty
  date: 2026-12-22T13:43:42Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 9.27426e+08
  max_constraint_violation: 17.1799
  feasible: false
  evaluations: 1550
  seconds: 0.451165
  nlopt_status: 3
  settings.step_length: 0.6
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
  constraint.periodicity: -0.651157
  constraint.eigenvalue: -0.539233
  constraint.phase_velocity: 17.1799
  constraint.torque_q31: -0.510203
  constraint.torque_q32: -0.887633
  constraint.torque_q41: -0.691697
  constraint.torque_q42: -0.981613
  constraint.normal_force: -0.340079
  constraint.friction+: -0.260004
  constraint.friction-: 0.024936
  constraint.torso: 0.141541
  constraint.contact_pull: 0.409205
  constraint.reach: -0.0244014
  constraint.clearance: 0.185606
  constraint.corner_current_back: -3.92439
  constraint.corner_target_near: -2.46593
  constraint.clearance_mid: -2.81641
  constraint.swing_descent: -18.8244
  constraint.touchdown_forward: -8.86995
  constraint.impact_friction+: -0.408867
  constraint.impact_friction-: -0.587152
  constraint.liftoff: -0.138732
  constraint.speed_min: 0.999994
