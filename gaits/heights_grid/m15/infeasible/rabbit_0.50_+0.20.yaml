format: rcbf-gait-1
model:
  file: models/rabbit.yaml
  load_mass: 15
  load_position: 0.23999999999999999
  rotor_inertia: false
  femur_length: 0.40000000000000002
  tibia_length: 0.40000000000000002
phase:
  theta_plus: -0.594526391899874
  theta_minus: 0.12475627663844852
bezier:
  degree: 5
  coefficients:
    q31: [-1.3593089178111137, -2.3165770856151227, -0.69960398464064855, 0.4467301405887571, 0.27163449177448779, -0.23217848719252068]
    q32: [-0.23217848719252068, -1.1361136766045277, 1.1187117139492262, -1.4999999999999492, -1.4999999997166085, -1.3593089178111137]
    q41: [0.92902313911778656, 1.233213998961372, 0, 0, 0, 0.11332761495724526]
    q42: [0.11332761495724526, 0.31201765998610498, 1.8, 1.8, 1.8, 0.92902313911778656]
properties:
  dtheta_plus: 0
  step_length: 0.5
  step_height: 0.20000000000000001
  step_duration: 719282.66853832186
  speed: 6.9513700506098193e-07
  max_abs_torque: 138.32043812074028
  min_normal_force_mg: 0.49173149421125778
  max_friction_ratio: 1.2158983538835488
  swing_clearance_mid: 0.20473788343744614
  cost_of_transport: 1.4386253572756198
  torque_cost: 9554222125.4375954
  zero_dynamics_eigenvalue: 0.45188690443456708
  impact_friction_ratio: 0.15274750345360463
  liftoff_velocity: 0
provenance:
  command: rcbf gait library --clearance-floor 0.06 --descent-rate 0.1 --speed-min 0.3 --friction 0.5 --torso-max 0.6 --reach-r1 0.5 --step-first 0.3 --step-spacing 0.05 --step-count 8 --max-seconds 60 --height-min -0.2 --height-max 0.2 --height-spacing 0.05 --out gaits/heights_grid --loads 0,5,10,15,20 (load 15 kg) (step 0.5 m, height 0.2 m, degree 5, started from rabbit_0.50_+0.10.yaml)
  rcbf_version: 0.1.0
  git: 1323ce1-dirty
  date: 2026-12-22T11:14:43Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 8.02688e+09
  max_constraint_violation: 191.73
  feasible: false
  evaluations: 485
  seconds: 0.115619
  nlopt_status: "stopped: nlopt roundoff-limited"
  settings.step_length: 0.5
  settings.step_height: 0.2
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
  constraint.periodicity: -1.00771
  constraint.eigenvalue: -0.448113
  constraint.phase_velocity: 191.73
  constraint.torque_q31: -0.177481
  constraint.torque_q32: -0.610188
  constraint.torque_q41: -0.703435
  constraint.torque_q42: -0.981148
  constraint.normal_force: -0.292774
  constraint.friction+: -0.481554
  constraint.friction-: 0.393847
  constraint.torso: 0.107298
  constraint.reach: -0.4
  constraint.clearance: 0.226459
  constraint.corner_current_back: -4.48076
  constraint.corner_target_near: -1.45209
  constraint.clearance_mid: -3.09476
  constraint.swing_descent: -17.4075
  constraint.impact_friction+: -0.645263
  constraint.impact_friction-: -0.343271
  constraint.liftoff: -0.154796
  constraint.speed_min: 0.999997
