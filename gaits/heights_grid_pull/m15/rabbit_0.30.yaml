format: rcbf-gait-1
model:
  file: models/rabbit.yaml
  load_mass: 15
  load_position: 0.23999999999999999
  rotor_inertia: false
  femur_length: 0.40000000000000002
  tibia_length: 0.40000000000000002
phase:
  theta_plus: -0.19321540010041771
  theta_minus: 0.18595332930745059
bezier:
  degree: 5
  coefficients:
    q31: [-0.33755536226187804, -0.22654099541405151, -0.014270569650130538, 0.077282757750836012, 0.047327483850892638, 0.027769269923469848]
    q32: [0.027769269923469848, -0.079806634047848796, -0.27650290315511572, -0.91639402428276029, -0.60035823585002945, -0.33755536226187804]
    q41: [0.18679255206936757, 0.051797433392236858, 0, 0, 0, 0.21448074651440832]
    q42: [0.21448074651440832, 0.50003396657625721, 1.8, 1.2698505549876331, 0.53499631305464768, 0.18679255206936757]
properties:
  dtheta_plus: 0.60243114862256442
  step_length: 0.29999999999999999
  step_duration: 0.99996801323562301
  speed: 0.30000959633626884
  max_abs_torque: 23.393555204652525
  min_normal_force_mg: 0.96614769866552919
  max_friction_ratio: 0.27897365217947667
  swing_clearance_mid: 0.12732499465926123
  cost_of_transport: 0.17889765174205172
  torque_cost: 593.20220430559618
  zero_dynamics_eigenvalue: 0.73795678310163293
  impact_friction_ratio: 0.10740686106049538
  liftoff_velocity: 0.30572299413215837
provenance:
  command: rcbf gait library --clearance-floor 0.06 --descent-rate 0.1 --speed-min 0.3 --friction 0.5 --torso-max 0.6 --reach-r1 0.5 --touchdown-forward 0 --contact-pull-mass 200 --step-first 0.3 --step-spacing 0.05 --step-count 8 --max-seconds 60 --height-min -0.2 --height-max 0.2 --height-spacing 0.05 --out gaits/heights_grid_pull --loads 0,5,10,15,20 (load 15 kg) (step 0.3 m, degree 5, started from rabbit_0.35.yaml)
  rcbf_version: 0.1.0
  git: 36f80cc-dirty
  date: 2026-12-22T13:42:27Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 593.195
  max_constraint_violation: 5.15919e-06
  feasible: true
  evaluations: 510
  seconds: 0.123612
  nlopt_status: 3
  settings.step_length: 0.3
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
  constraint.periodicity: 4.06879e-06
  constraint.eigenvalue: -0.162043
  constraint.phase_velocity: -0.428998
  constraint.torque_q31: -0.976235
  constraint.torque_q32: -0.990044
  constraint.torque_q41: -0.988337
  constraint.torque_q42: -0.99196
  constraint.normal_force: -0.766152
  constraint.friction+: -0.213547
  constraint.friction-: -0.506009
  constraint.torso: -0.906831
  constraint.contact_pull: 5.15919e-06
  constraint.reach: -0.4
  constraint.clearance: 3.31737e-07
  constraint.clearance_mid: -1.5465
  constraint.swing_descent: -4.8916
  constraint.touchdown_forward: 2.84947e-06
  constraint.impact_friction+: -0.603933
  constraint.impact_friction-: -0.390348
  constraint.liftoff: -0.376519
  constraint.speed_min: 6.66189e-08
