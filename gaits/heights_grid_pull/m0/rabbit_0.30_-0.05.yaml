format: rcbf-gait-1
model:
  file: models/rabbit.yaml
  load_mass: 0
  rotor_inertia: false
  femur_length: 0.40000000000000002
  tibia_length: 0.40000000000000002
phase:
  theta_plus: -0.18767653566943496
  theta_minus: 0.20436578747611317
bezier:
  degree: 5
  coefficients:
    q31: [-0.26126286460203907, -0.13400001035533987, -0.14835728010636706, 0.39423131288515861, -0.13470329364272585, -0.1280663352210458]
    q32: [-0.1280663352210458, -0.13459447289601797, -0.4018511984526083, -0.74234628721020668, -0.50594438111598861, -0.26126286460203907]
    q41: [0.21454466219478513, 0.089640430773990393, 1.3723276292741064e-15, 2.2234064294009669e-16, 0.57407821203725806, 0.73223624972389478]
    q42: [0.73223624972389478, 0.85197179723808869, 0.8966838502428669, 1.7999999999999998, 0.54746497765566804, 0.21454466219478513]
properties:
  dtheta_plus: 0.66462294802214239
  step_length: 0.29999999999999993
  step_height: -0.050000000000000003
  step_duration: 0.99997501351554552
  speed: 0.30000749613263827
  max_abs_torque: 44.836794415021352
  min_normal_force_mg: 0.800189681619075
  max_friction_ratio: 0.37380274998075408
  swing_clearance_mid: 0.11430369230304738
  cost_of_transport: 0.29429821967548397
  torque_cost: 1153.6836282116597
  zero_dynamics_eigenvalue: 0.59491359370100405
  impact_friction_ratio: 0.088240805794251503
  liftoff_velocity: 0.37150342601905673
provenance:
  command: rcbf gait library --clearance-floor 0.06 --descent-rate 0.1 --speed-min 0.3 --friction 0.5 --torso-max 0.6 --reach-r1 0.5 --touchdown-forward 0 --contact-pull-mass 200 --step-first 0.3 --step-spacing 0.05 --step-count 8 --max-seconds 60 --height-min -0.2 --height-max 0.2 --height-spacing 0.05 --out gaits/heights_grid_pull --loads 0,5,10,15,20 (load 0 kg) (step 0.3 m, height -0.05 m, degree 5, started from rabbit_0.30.yaml)
  rcbf_version: 0.1.0
  git: 36f80cc-dirty
  date: 2026-12-22T13:43:19Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 1153.68
  max_constraint_violation: 4.04335e-06
  feasible: true
  evaluations: 884
  seconds: 0.216183
  nlopt_status: 3
  settings.step_length: 0.3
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
  constraint.periodicity: 4.04335e-06
  constraint.eigenvalue: -0.305086
  constraint.phase_velocity: -0.642296
  constraint.torque_q31: -0.910653
  constraint.torque_q32: -0.989179
  constraint.torque_q41: -0.940381
  constraint.torque_q42: -0.988476
  constraint.normal_force: -0.60019
  constraint.friction+: -0.12162
  constraint.friction-: -0.335598
  constraint.torso: -0.819046
  constraint.contact_pull: 3.63287e-06
  constraint.reach: -0.4
  constraint.clearance: -2.02804e-07
  constraint.corner_previous_front: 4.67422e-08
  constraint.corner_current_front: -1.88306
  constraint.clearance_mid: -1.28607
  constraint.swing_descent: -6.47296
  constraint.touchdown_forward: 3.67384e-06
  constraint.impact_friction+: -0.585964
  constraint.impact_friction-: -0.410165
  constraint.liftoff: -0.369057
  constraint.speed_min: -1.61368e-06
