format: rcbf-gait-1
model:
  file: models/rabbit.yaml
  load_mass: 20
  load_position: 0.23999999999999999
  rotor_inertia: false
  femur_length: 0.40000000000000002
  tibia_length: 0.40000000000000002
phase:
  theta_plus: -0.093518960876135315
  theta_minus: 0.31339142492912853
bezier:
  degree: 5
  coefficients:
    q31: [-0.064938835732935074, 0.099200162784687712, -0.073764747469238681, 0.18099106831220091, 0.051814295302424151, -0.025671069202604008]
    q32: [-0.025671069202604008, -0.19641387442769431, -0.85438431813920823, -0.58369120114194994, -0.29874925238750011, -0.064938835732935074]
    q41: [0.1008426267423449, -0.084064431672546486, 6.0733485535617821e-13, 0.037773230222696186, 0.49892199349502186, 0.8361278652922105]
    q42: [0.8361278652922105, 1.2814398126608011, 1.8, 1.7045373438389888, 0.82915906992399657, 0.1008426267423449]
properties:
  dtheta_plus: 0.62865811152552031
  step_length: 0.30000000000000004
  step_height: -0.10000000000000001
  step_duration: 0.59463923005773245
  speed: 0.50450758180026833
  max_abs_torque: 22.838551003559946
  min_normal_force_mg: 0.1999994127101315
  max_friction_ratio: 0.21401059840484316
  swing_clearance_mid: 0.2083201140486062
  cost_of_transport: 0.27038024806354122
  torque_cost: 168.60496223949519
  zero_dynamics_eigenvalue: 0.35912537150369001
  impact_friction_ratio: 0.14259713822896708
  liftoff_velocity: 0.71426731589423642
provenance:
  command: rcbf gait library --clearance-floor 0.06 --descent-rate 0.1 --speed-min 0.3 --friction 0.5 --torso-max 0.6 --reach-r1 0.5 --step-first 0.3 --step-spacing 0.05 --step-count 8 --max-seconds 60 --height-min -0.2 --height-max 0.2 --height-spacing 0.05 --out gaits/heights_grid --loads 0,5,10,15,20 (load 20 kg) (step 0.3 m, height -0.1 m, degree 5, started from gaits/heights_grid/m15/rabbit_0.30_-0.10.yaml)
  rcbf_version: 0.1.0
  git: 1323ce1-dirty
  date: 2026-12-22T11:15:15Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 168.604
  max_constraint_violation: 4.02749e-06
  feasible: true
  evaluations: 556
  seconds: 0.0907761
  nlopt_status: 3
  settings.step_length: 0.3
  settings.step_height: -0.1
  settings.stone_width: 0.05
  settings.corner_clearance: 0.02
  settings.speed: free
  settings.reach_R1: 0.5
  settings.speed_min: 0.3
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
  constraint.periodicity: -4.02749e-06
  constraint.eigenvalue: -0.540875
  constraint.phase_velocity: -3.88533
  constraint.torque_q31: -0.998364
  constraint.torque_q32: -0.993387
  constraint.torque_q41: -0.976818
  constraint.torque_q42: -0.994708
  constraint.normal_force: 3.04752e-06
  constraint.friction+: -0.0732006
  constraint.friction-: -0.125919
  constraint.torso: -0.868331
  constraint.reach: -0.4
  constraint.clearance: -3.22881e-08
  constraint.corner_previous_front: -0.24152
  constraint.corner_current_front: -2.84668
  constraint.clearance_mid: -3.1664
  constraint.swing_descent: -8.16706
  constraint.impact_friction+: -0.636162
  constraint.impact_friction-: -0.353824
  constraint.liftoff: -0.494436
  constraint.speed_min: -0.681698
