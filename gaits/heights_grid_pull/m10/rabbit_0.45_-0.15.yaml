format: rcbf-gait-1
model:
  file: models/rabbit.yaml
  load_mass: 10
  load_position: 0.23999999999999999
  rotor_inertia: false
  femur_length: 0.40000000000000002
  tibia_length: 0.40000000000000002
phase:
  theta_plus: -0.23675877332599068
  theta_minus: 0.39604653970389891
bezier:
  degree: 5
  coefficients:
    q31: [-0.19703648501884219, -0.328063550885769, -0.18034085194040844, 0.64867122064380256, -0.072297276277177164, -0.098656724956346808]
    q32: [-0.098656724956346808, -0.30883273634795116, -0.77941667649537549, -0.20462232802241798, -0.28551711389625883, -0.19703648501884219]
    q41: [0.039925891553795306, -0.0043030326333075783, 1.1377869325666896e-20, 0.25774626020444702, 0.92314633202486196, 1.1087769974885837]
    q42: [1.1087769974885837, 1.2059771222278834, 1.5319264032900628, 0.82295998229605127, 0, 0.039925891553795306]
properties:
  dtheta_plus: 0.56427285016724882
  step_length: 0.44999999999999996
  step_height: -0.14999999999999999
  step_duration: 1.4601499720629358
  speed: 0.30818752087789236
  max_abs_torque: 73.344357153510259
  min_normal_force_mg: 0.97709988913454704
  max_friction_ratio: 0.50000372792032222
  swing_clearance_mid: 0.082231957068685579
  cost_of_transport: 0.46591835772833901
  torque_cost: 3886.2905008800312
  zero_dynamics_eigenvalue: 0.46614582478174538
  impact_friction_ratio: 0.15928349874291067
  liftoff_velocity: 0.32977623467770345
provenance:
  command: rcbf gait library --clearance-floor 0.06 --descent-rate 0.1 --speed-min 0.3 --friction 0.5 --torso-max 0.6 --reach-r1 0.5 --touchdown-forward 0 --contact-pull-mass 200 --step-first 0.3 --step-spacing 0.05 --step-count 8 --max-seconds 60 --height-min -0.2 --height-max 0.2 --height-spacing 0.05 --out gaits/heights_grid_pull --loads 0,5,10,15,20 (load 10 kg) (step 0.45 m, height -0.15 m, degree 5, started from rabbit_0.45_-0.10.yaml)
  rcbf_version: 0.1.0
  git: 36f80cc-dirty
  date: 2026-12-22T13:41:14Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 3886.29
  max_constraint_violation: 3.81019e-06
  feasible: true
  evaluations: 2312
  seconds: 0.536264
  nlopt_status: 3
  settings.step_length: 0.45
  settings.step_height: -0.15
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
  constraint.periodicity: 2.01427e-07
  constraint.eigenvalue: -0.433854
  constraint.phase_velocity: -2.22345e-05
  constraint.torque_q31: -0.923392
  constraint.torque_q32: -0.987162
  constraint.torque_q41: -0.76111
  constraint.torque_q42: -0.977535
  constraint.normal_force: -0.778556
  constraint.friction+: 3.81019e-06
  constraint.friction-: -0.468121
  constraint.torso: -0.639093
  constraint.contact_pull: 4.24132e-07
  constraint.reach: -5.58503e-06
  constraint.clearance: 7.19324e-07
  constraint.corner_previous_front: -3.97316e-08
  constraint.corner_current_front: -1.65119
  constraint.clearance_mid: -0.644639
  constraint.swing_descent: -6.94732
  constraint.touchdown_forward: -5.27688
  constraint.impact_friction+: -0.651076
  constraint.impact_friction-: -0.336475
  constraint.liftoff: -0.22094
  constraint.speed_min: -0.0272889
