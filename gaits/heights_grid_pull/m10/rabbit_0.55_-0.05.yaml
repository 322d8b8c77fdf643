format: rcbf-gait-1
model:
  file: models/rabbit.yaml
  load_mass: 10
  load_position: 0.23999999999999999
  rotor_inertia: false
  femur_length: 0.40000000000000002
  tibia_length: 0.40000000000000002
phase:
  theta_plus: -0.2618934712913264
  theta_minus: 0.44298615347604314
bezier:
  degree: 5
  coefficients:
    q31: [-0.11992517498981128, -0.010678977745974011, 0.044146248604904535, 0.14556064868506668, 0.42920073179592644, 0.57684593086456359]
    q32: [0.57684593086456359, 0.60641464069220596, -0.15050550339141727, -1.2815350087482411, -0.26645477701112308, -0.11992517498981128]
    q41: [0.012492078975093119, 0.032504077697730338, 1.9420263194878246e-16, 5.7618569204026526e-17, 1.8243395617963121e-15, 0.028709116801082377]
    q42: [0.028709116801082377, 0.15203302562242013, 1.100759996308686, 1.7999999999999234, 0, 0.012492078975093119]
properties:
  dtheta_plus: 1.0479649036903667
  step_length: 0.55000000000000004
  step_height: -0.050000000000000003
  step_duration: 1.2073677142271555
  speed: 0.45553644802574406
  max_abs_torque: 42.762654223808241
  min_normal_force_mg: 1.0040824048916495
  max_friction_ratio: 0.40428202737635111
  swing_clearance_mid: 0.082350663361678178
  cost_of_transport: 0.20511403578170542
  torque_cost: 798.31035379821594
  zero_dynamics_eigenvalue: 0.55744867470991022
  impact_friction_ratio: 0.24542880882473889
  liftoff_velocity: 0.50935543468508604
provenance:
  command: rcbf gait library --clearance-floor 0.06 --descent-rate 0.1 --speed-min 0.3 --friction 0.5 --torso-max 0.6 --reach-r1 0.5 --touchdown-forward 0 --contact-pull-mass 200 --step-first 0.3 --step-spacing 0.05 --step-count 8 --max-seconds 60 --height-min -0.2 --height-max 0.2 --height-spacing 0.05 --out gaits/heights_grid_pull --loads 0,5,10,15,20 (load 10 kg) (step 0.55 m, height -0.05 m, degree 5, started from rabbit_0.55.yaml)
  rcbf_version: 0.1.0
  git: 36f80cc-dirty
  date: 2026-12-22T13:41:21Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 798.311
  max_constraint_violation: 3.236e-06
  feasible: true
  evaluations: 770
  seconds: 0.197369
  nlopt_status: 3
  settings.step_length: 0.55
  settings.step_height: -0.05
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
  constraint.periodicity: 4.27304e-07
  constraint.eigenvalue: -0.342551
  constraint.phase_velocity: -0.85358
  constraint.torque_q31: -0.918727
  constraint.torque_q32: -0.957563
  constraint.torque_q41: -0.975826
  constraint.torque_q42: -0.986927
  constraint.normal_force: -0.804238
  constraint.friction+: -0.106298
  constraint.friction-: -0.381248
  constraint.torso: -0.752976
  constraint.contact_pull: 3.236e-06
  constraint.reach: -0.4
  constraint.clearance: -0.0274622
  constraint.corner_previous_front: 2.5334e-07
  constraint.corner_current_front: -1.25286
  constraint.clearance_mid: -0.647013
  constraint.swing_descent: -4.3729
  constraint.touchdown_forward: -1.27219e-07
  constraint.impact_friction+: -0.723944
  constraint.impact_friction-: -0.247234
  constraint.liftoff: -0.329444
  constraint.speed_min: -0.51845
