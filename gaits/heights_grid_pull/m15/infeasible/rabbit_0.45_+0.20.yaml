format: rcbf-gait-1
model:
  file: models/rabbit.yaml
  load_mass: 15
  load_position: 0.23999999999999999
  rotor_inertia: false
  femur_length: 0.40000000000000002
  tibia_length: 0.40000000000000002
phase:
  theta_plus: -0.58417068946944539
  theta_minus: 0.069226579046288705
bezier:
  degree: 5
  coefficients:
    q31: [-1.3699996254205087, -2.3074732788265551, -0.56088346142001622, 0.16512159163568235, 0.2616124417638665, -0.30448978091331302]
    q32: [-0.30448978091331302, -1.2389117429719727, 1.4643147323575458, -1.4999999998324003, -1.4999999993710884, -1.3699996254205087]
    q41: [0.92619964483661443, 1.1208473857194745, 0, 0, 0, 0.10197449285369108]
    q42: [0.10197449285369108, 0.27251239559064228, 1.8, 1.8, 1.8, 0.92619964483661443]
properties:
  dtheta_plus: 0
  step_length: 0.45000000000000007
  step_height: 0.20000000000000001
  step_duration: 653397.26851573261
  speed: 6.8870811324667311e-07
  max_abs_torque: 155.8116384477687
  min_normal_force_mg: 0.3898837054212545
  max_friction_ratio: 1.5522090594190634
  swing_clearance_mid: 0.22188250714957045
  cost_of_transport: 1.6932507932113405
  torque_cost: 11539950411.653355
  zero_dynamics_eigenvalue: 0.47948074398023588
  impact_friction_ratio: 0.10679903812638357
  liftoff_velocity: 0
provenance:
  command: rcbf gait library --clearance-floor 0.06 --descent-rate 0.1 --speed-min 0.3 --friction 0.5 --torso-max 0.6 --reach-r1 0.5 --touchdown-forward 0 --contact-pull-mass 200 --step-first 0.3 --step-spacing 0.05 --step-count 8 --max-seconds 60 --height-min -0.2 --height-max 0.2 --height-spacing 0.05 --out gaits/heights_grid_pull --loads 0,5,10,15,20 (load 15 kg) (step 0.45 m, height 0.2 m, degree 5, started from rabbit_0.45_+0.10.yaml)
  rcbf_version: 0.1.0
  git: 36f80cc-dirty
  date: 2026-12-22T13:42:48Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 1.01429e+10
  max_constraint_violation: 264.972
  feasible: false
  evaluations: 1149
  seconds: 0.232324
  nlopt_status: "stopped: nlopt roundoff-limited"
  settings.step_length: 0.45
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
  constraint.periodicity: -1.25499
  constraint.eigenvalue: -0.420519
  constraint.phase_velocity: 264.972
  constraint.torque_q31: 0.0291181
  constraint.torque_q32: -0.506562
  constraint.torque_q41: -0.683874
  constraint.torque_q42: -0.980379
  constraint.normal_force: -0.191068
  constraint.friction+: -0.532852
  constraint.friction-: 0.482017
  constraint.torso: 0.125221
  constraint.contact_pull: -0.391068
  constraint.reach: -0.4
  constraint.clearance: 0.247145
  constraint.corner_current_back: -4.52613
  constraint.corner_target_near: -1.50976
  constraint.clearance_mid: -3.43765
  constraint.swing_descent: -19.915
  constraint.touchdown_forward: -0.934368
  constraint.impact_friction+: -0.603368
  constraint.impact_friction-: -0.390978
  constraint.liftoff: -0.188598
  constraint.speed_min: 0.999997
