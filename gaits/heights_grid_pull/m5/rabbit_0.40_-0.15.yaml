format: rcbf-gait-1
model:
  file: models/rabbit.yaml
  load_mass: 5
  load_position: 0.23999999999999999
  rotor_inertia: false
  femur_length: 0.40000000000000002
  tibia_length: 0.40000000000000002
phase:
  theta_plus: -0.22569386626014154
  theta_minus: 0.34020810461822271
bezier:
  degree: 5
  coefficients:
    q31: [-0.27944881336707517, -0.27126607193156793, -0.089555450049527308, 0.41773809091601843, -0.18431681532013591, -0.21208737467288324]
    q32: [-0.21208737467288324, -0.37513969797837537, -0.39176021744362793, -0.74116328794995856, -0.55848264742865872, -0.27944881336707517]
    q41: [0.18406709994320861, -0.092454901710337462, 5.8233515123733148e-22, 0.43935645305625115, 1.0074792952521388, 1.1811481643115531]
    q42: [1.1811481643115531, 1.2349694581019524, 1.1687007053889393, 1.8, 0.69026158369534119, 0.18406709994320861]
properties:
  dtheta_plus: 0.54573069319846257
  step_length: 0.39999999999999997
  step_height: -0.14999999999999999
  step_duration: 1.3174584618428291
  speed: 0.30361488546704513
  max_abs_torque: 72.35655410863265
  min_normal_force_mg: 0.88150227327005348
  max_friction_ratio: 0.50000000127043154
  swing_clearance_mid: 0.14452735375574283
  cost_of_transport: 0.51651904805180715
  torque_cost: 3682.157776187968
  zero_dynamics_eigenvalue: 0.4660169581010824
  impact_friction_ratio: 0.13719867866179297
  liftoff_velocity: 0.31407165802643983
provenance:
  command: rcbf gait library --clearance-floor 0.06 --descent-rate 0.1 --speed-min 0.3 --friction 0.5 --torso-max 0.6 --reach-r1 0.5 --touchdown-forward 0 --contact-pull-mass 200 --step-first 0.3 --step-spacing 0.05 --step-count 8 --max-seconds 60 --height-min -0.2 --height-max 0.2 --height-spacing 0.05 --out gaits/heights_grid_pull --loads 0,5,10,15,20 (load 5 kg) (step 0.4 m, height -0.15 m, degree 5, started from rabbit_0.40_-0.10.yaml)
  rcbf_version: 0.1.0
  git: 36f80cc-dirty
  date: 2026-12-22T13:41:55Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 3682.15
  max_constraint_violation: 4.54491e-06
  feasible: true
  evaluations: 3383
  seconds: 0.821565
  nlopt_status: 3
  settings.step_length: 0.4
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
  constraint.periodicity: -3.89834e-06
  constraint.eigenvalue: -0.433983
  constraint.phase_velocity: -0.172468
  constraint.torque_q31: -0.932713
  constraint.torque_q32: -0.982307
  constraint.torque_q41: -0.768806
  constraint.torque_q42: -0.998335
  constraint.normal_force: -0.682365
  constraint.friction+: 7.32891e-07
  constraint.friction-: -0.426613
  constraint.torso: -0.69183
  constraint.contact_pull: 4.54491e-06
  constraint.reach: -0.4
  constraint.clearance: 4.52307e-09
  constraint.corner_previous_front: 8.484e-08
  constraint.corner_current_front: -2.55778
  constraint.clearance_mid: -1.89055
  constraint.swing_descent: -7.30252
  constraint.touchdown_forward: -1.11844e-08
  constraint.impact_friction+: -0.631285
  constraint.impact_friction-: -0.359434
  constraint.liftoff: -0.221157
  constraint.speed_min: -0.0120879
