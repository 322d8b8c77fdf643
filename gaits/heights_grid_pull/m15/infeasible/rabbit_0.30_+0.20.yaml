format: rcbf-gait-1
model:
  file: models/rabbit.yaml
  load_mass: 15
  load_position: 0.23999999999999999
  rotor_inertia: false
  femur_length: 0.40000000000000002
  tibia_length: 0.40000000000000002
phase:
  theta_plus: -0.5023541485952695
  theta_minus: -0.022999431707113493
bezier:
  degree: 5
  coefficients:
    q31: [-1.378452870327739, -2.0656353503481668, -0.45453244210993154, -0.25684885767714966, -0.0038539572743743751, -0.52928416968870151]
    q32: [-0.52928416968870151, -1.3433532384628581, 0.16785735374475044, -1.4999999946943676, -1.4999999999991984, -1.378452870327739]
    q41: [1.2000012, 1.5480413401347568, 0, 0, 0, 0.46037323249823697]
    q42: [0.46037323249823697, 1.1047824037730838, 1.8, 1.8, 1.8, 1.2000012]
properties:
  dtheta_plus: 0
  step_length: 0.29999999999999982
  step_height: 0.20000000000000001
  step_duration: 479354.71688815457
  speed: 6.2584134343669625e-07
  max_abs_torque: 77.805984978803693
  min_normal_force_mg: 0.14418424786199519
  max_friction_ratio: 0.87235849808491728
  swing_clearance_mid: 0.21803108961321835
  cost_of_transport: 1.1427727942801853
  torque_cost: 3820874313.5079336
  zero_dynamics_eigenvalue: 0.43741644431906629
  impact_friction_ratio: 0.018235019758942268
  liftoff_velocity: 0
provenance:
  command: rcbf gait library --clearance-floor 0.06 --descent-rate 0.1 --speed-min 0.3 --friction 0.5 --torso-max 0.6 --reach-r1 0.5 --touchdown-forward 0 --contact-pull-mass 200 --step-first 0.3 --step-spacing 0.05 --step-count 8 --max-seconds 60 --height-min -0.2 --height-max 0.2 --height-spacing 0.05 --out gaits/heights_grid_pull --loads 0,5,10,15,20 (load 15 kg) (step 0.3 m, height 0.2 m, degree 5, started from rabbit_0.30_+0.10.yaml)
  rcbf_version: 0.1.0
  git: 36f80cc-dirty
  date: 2026-12-22T13:42:37Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 2.76816e+09
  max_constraint_violation: 86.5519
  feasible: false
  evaluations: 437
  seconds: 0.163868
  nlopt_status: "stopped: nlopt roundoff-limited"
  settings.step_length: 0.3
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
  constraint.periodicity: -1.87281
  constraint.eigenvalue: -0.462584
  constraint.phase_velocity: 86.5519
  constraint.torque_q31: -0.817342
  constraint.torque_q32: -0.932444
  constraint.torque_q41: -0.546305
  constraint.torque_q42: -0.994038
  constraint.normal_force: 0.0548663
  constraint.friction+: -0.159436
  constraint.friction-: 0.0755415
  constraint.torso: -0.182034
  constraint.contact_pull: -0.145134
  constraint.reach: -0.4
  constraint.clearance: 0.287054
  constraint.corner_current_back: -4.95728
  constraint.corner_target_near: -1.03023
  constraint.clearance_mid: -3.36062
  constraint.swing_descent: -22.6429
  constraint.touchdown_forward: 1.85695
  constraint.impact_friction+: -0.481685
  constraint.impact_friction-: -0.518149
  constraint.liftoff: -0.132379
  constraint.speed_min: 0.999998
