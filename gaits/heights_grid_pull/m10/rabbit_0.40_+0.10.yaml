format: rcbf-gait-1
model:
  file: models/rabbit.yaml
  load_mass: 10
  load_position: 0.23999999999999999
  rotor_inertia: false
  femur_length: 0.40000000000000002
  tibia_length: 0.40000000000000002
phase:
  theta_plus: -0.31829900737595473
  theta_minus: 0.22645817116211556
bezier:
  degree: 5
  coefficients:
    q31: [-1.1281967238496904, -1.6754045469913548, -0.7555996437847099, 0.2128315558552514, 0.16791363884806212, -0.22893736086074895]
    q32: [-0.22893736086074895, -0.86968599041884387, 1.2157929029163643, -1.4826373769204328, -1.4657569262612042, -1.1281967238496904]
    q41: [0.96402145011401874, 1.130117802399689, 0, 0, 0, 0.25501708121227656]
    q42: [0.25501708121227656, 0.59689614859300966, 1.8, 1.2854351432930344, 1.8, 0.96402145011401874]
properties:
  dtheta_plus: 0.44023321041800545
  step_length: 0.39999999999999991
  step_height: 0.10000000000000001
  step_duration: 1.3333322033312656
  speed: 0.30000025425068066
  max_abs_torque: 104.41279996460774
  min_normal_force_mg: 0.98274648867456804
  max_friction_ratio: 0.34645478011750908
  swing_clearance_mid: 0.25002843454862428
  cost_of_transport: 0.70368821046884245
  torque_cost: 7324.8913328771923
  zero_dynamics_eigenvalue: 0.52276237867782538
  impact_friction_ratio: 0.1680652836459115
  liftoff_velocity: 0.1223040173333079
provenance:
  command: rcbf gait library --clearance-floor 0.06 --descent-rate 0.1 --speed-min 0.3 --friction 0.5 --torso-max 0.6 --reach-r1 0.5 --touchdown-forward 0 --contact-pull-mass 200 --step-first 0.3 --step-spacing 0.05 --step-count 8 --max-seconds 60 --height-min -0.2 --height-max 0.2 --height-spacing 0.05 --out gaits/heights_grid_pull --loads 0,5,10,15,20 (load 10 kg) (step 0.4 m, height 0.1 m, degree 5, started from rabbit_0.40_+0.05.yaml)
  rcbf_version: 0.1.0
  git: 36f80cc-dirty
  date: 2026-12-22T13:41:07Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 7324.89
  max_constraint_violation: 3.11361e-06
  feasible: true
  evaluations: 4371
  seconds: 1.12062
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
  constraint.periodicity: 2.31024e-07
  constraint.eigenvalue: -0.377238
  constraint.phase_velocity: -0.834234
  constraint.torque_q31: -0.850072
  constraint.torque_q32: -0.800641
  constraint.torque_q41: -0.515465
  constraint.torque_q42: -0.971304
  constraint.normal_force: -0.782747
  constraint.friction+: -0.361142
  constraint.friction-: -0.254355
  constraint.torso: -2.09578e-07
  constraint.contact_pull: -0.597441
  constraint.reach: -1.04082e-05
  constraint.clearance: 3.54185e-07
  constraint.corner_current_back: -3.67254
  constraint.corner_target_near: -2.31389
  constraint.clearance_mid: -4.00057
  constraint.swing_descent: -21.5195
  constraint.touchdown_forward: -6.48835
  constraint.impact_friction+: -0.327344
  constraint.impact_friction-: -0.658826
  constraint.liftoff: -0.209756
  constraint.speed_min: 3.11361e-06
