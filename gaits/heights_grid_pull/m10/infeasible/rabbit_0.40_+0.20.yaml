format: rcbf-gait-1
model:
  file: models/rabbit.yaml
  load_mass: 10
  load_position: 0.23999999999999999
  rotor_inertia: false
  femur_length: 0.40000000000000002
  tibia_length: 0.40000000000000002
phase:
  theta_plus: -0.53214610524686745
  theta_minus: 0.061968943853623851
bezier:
  degree: 5
  coefficients:
    q31: [-1.2115655656978799, -1.9228885112508505, -0.3483403773299289, 0.30553583526383021, 0.36870184635126141, -0.17551972916579112]
    q32: [-0.17551972916579112, -0.93085442897722825, 1.4999999822296091, -1.4695481862242463, -1.5, -1.2115655656978799]
    q41: [1.0558968679996732, 1.2087172187286628, 0, 0, 0, 0.17203529313647831]
    q42: [0.17203529313647831, 0.39043992794181648, 1.8, 1.8, 1.8, 1.0558968679996732]
properties:
  dtheta_plus: 0
  step_length: 0.40000000000000002
  step_height: 0.20000000000000001
  step_duration: 594115.0491004911
  speed: 6.7327027080969014e-07
  max_abs_torque: 140.71969967950662
  min_normal_force_mg: 0.38341334958310447
  max_friction_ratio: 1.2771849382812672
  swing_clearance_mid: 0.21354630331628632
  cost_of_transport: 1.7556957329047544
  torque_cost: 10205181635.348961
  zero_dynamics_eigenvalue: 0.51662784809785312
  impact_friction_ratio: 0.090409567212896919
  liftoff_velocity: 0
provenance:
  command: rcbf gait library --clearance-floor 0.06 --descent-rate 0.1 --speed-min 0.3 --friction 0.5 --torso-max 0.6 --reach-r1 0.5 --touchdown-forward 0 --contact-pull-mass 200 --step-first 0.3 --step-spacing 0.05 --step-count 8 --max-seconds 60 --height-min -0.2 --height-max 0.2 --height-spacing 0.05 --out gaits/heights_grid_pull --loads 0,5,10,15,20 (load 10 kg) (step 0.4 m, height 0.2 m, degree 5, started from rabbit_0.40_+0.10.yaml)
  rcbf_version: 0.1.0
  git: 36f80cc-dirty
  date: 2026-12-22T13:41:08Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 9.29099e+09
  max_constraint_violation: 184.545
  feasible: false
  evaluations: 1037
  seconds: 0.346546
  nlopt_status: 3
  settings.step_length: 0.4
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
  constraint.periodicity: -1.4006
  constraint.eigenvalue: -0.383372
  constraint.phase_velocity: 184.545
  constraint.torque_q31: -0.124854
  constraint.torque_q32: -0.592755
  constraint.torque_q41: -0.599605
  constraint.torque_q42: -0.980334
  constraint.normal_force: -0.183413
  constraint.friction+: -0.397407
  constraint.friction-: 0.387323
  constraint.torso: -0.305009
  constraint.contact_pull: -0.383413
  constraint.reach: -2.37082e-07
  constraint.clearance: 0.256749
  constraint.corner_current_back: -4.61349
  constraint.corner_target_near: -2.58831
  constraint.clearance_mid: -3.27093
  constraint.swing_descent: -25.4243
  constraint.touchdown_forward: -10.4016
  constraint.impact_friction+: -0.407927
  constraint.impact_friction-: -0.588011
  constraint.liftoff: -0.196125
  constraint.speed_min: 0.999997
