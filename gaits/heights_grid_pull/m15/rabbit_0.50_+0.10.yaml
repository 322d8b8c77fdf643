format: rcbf-gait-1
model:
  file: models/rabbit.yaml
  load_mass: 15
  load_position: 0.23999999999999999
  rotor_inertia: false
  femur_length: 0.40000000000000002
  tibia_length: 0.40000000000000002
phase:
  theta_plus: -0.37847238904459191
  theta_minus: 0.2998274186496529
bezier:
  degree: 5
  coefficients:
    q31: [-1.1680419805217395, -1.7246270556038512, -0.88816489908538643, 0.54537306436426392, 0.19329780507218117, -0.062904130847921513]
    q32: [-0.062904130847921513, -0.5593245140510078, 1.12369644789412, -1.304344307924058, -1.5, -1.1680419805217395]
    q41: [0.93459933422738961, 1.2009628994438177, 0, 0, 0, 0.080923250268243485]
    q42: [0.080923250268243485, 0.22447028023873697, 1.8, 0.4820723845324984, 1.8, 0.93459933422738961]
properties:
  dtheta_plus: 0.58859224770710039
  step_length: 0.5
  step_height: 0.10000000000000001
  step_duration: 1.4431671277964864
  speed: 0.34646021958900203
  max_abs_torque: 117.17200261416812
  min_normal_force_mg: 1.0999627151970301
  max_friction_ratio: 0.3973805145720552
  swing_clearance_mid: 0.14635131496926401
  cost_of_transport: 0.58824289816928554
  torque_cost: 7167.3367833399416
  zero_dynamics_eigenvalue: 0.49873674895003473
  impact_friction_ratio: 0.039987248957245633
  liftoff_velocity: 0.10914429403498721
provenance:
  command: rcbf gait library --clearance-floor 0.06 --descent-rate 0.1 --speed-min 0.3 --friction 0.5 --torso-max 0.6 --reach-r1 0.5 --touchdown-forward 0 --contact-pull-mass 200 --step-first 0.3 --step-spacing 0.05 --step-count 8 --max-seconds 60 --height-min -0.2 --height-max 0.2 --height-spacing 0.05 --out gaits/heights_grid_pull --loads 0,5,10,15,20 (load 15 kg) (step 0.5 m, height 0.1 m, degree 5, started from rabbit_0.50_+0.05.yaml)
  rcbf_version: 0.1.0
  git: 36f80cc-dirty
  date: 2026-12-22T13:42:52Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 7167.33
  max_constraint_violation: 1.6792e-06
  feasible: true
  evaluations: 5437
  seconds: 1.27167
  nlopt_status: 3
  settings.step_length: 0.5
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
  constraint.periodicity: -1.6792e-06
  constraint.eigenvalue: -0.401263
  constraint.phase_velocity: -0.893225
  constraint.torque_q31: -0.796875
  constraint.torque_q32: -0.741239
  constraint.torque_q41: -0.389808
  constraint.torque_q42: -0.963917
  constraint.normal_force: -0.899962
  constraint.friction+: -0.231679
  constraint.friction-: -0.197269
  constraint.torso: 1.27534e-11
  constraint.contact_pull: -0.774542
  constraint.reach: 8.58869e-12
  constraint.clearance: -1.13407e-11
  constraint.corner_current_back: -2.0641
  constraint.corner_target_near: -2.31701
  constraint.clearance_mid: -1.92703
  constraint.swing_descent: -17.0106
  constraint.touchdown_forward: -0.4072
  constraint.impact_friction+: -0.459645
  constraint.impact_friction-: -0.539556
  constraint.liftoff: -0.138788
  constraint.speed_min: -0.15491
