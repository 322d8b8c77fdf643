format: rcbf-gait-1
model:
  file: models/rabbit.yaml
  load_mass: 10
  load_position: 0.23999999999999999
  rotor_inertia: false
  femur_length: 0.40000000000000002
  tibia_length: 0.40000000000000002
phase:
  theta_plus: -0.54192009359251891
  theta_minus: 0.050289156722007018
bezier:
  degree: 5
  coefficients:
    q31: [-1.2368701231709074, -2.0138757248844494, -0.39201324193471393, 0.1815868462964802, 0.3878565001898831, -0.18981415648531735]
    q32: [-0.18981415648531735, -1.0011229772019516, 1.499999984762292, -1.4999999960583008, -1.4999999948324085, -1.2368701231709074]
    q41: [1.0226471159152555, 1.1408193365452997, 0, 0, 0, 0.11295368317312711]
    q42: [0.11295368317312711, 0.2694733823645194, 1.8, 1.8, 1.8, 1.0226471159152555]
properties:
  dtheta_plus: 0
  step_length: 0.40000000000000002
  step_height: 0.20000000000000001
  step_duration: 592209.25031452544
  speed: 6.75436933461539e-07
  max_abs_torque: 150.58312221806372
  min_normal_force_mg: 0.40137893052163998
  max_friction_ratio: 1.357303473220381
  swing_clearance_mid: 0.21140272412927669
  cost_of_transport: 1.8544612133836103
  torque_cost: 11396458908.427843
  zero_dynamics_eigenvalue: 0.52572574544536688
  impact_friction_ratio: 0.076239507121650035
  liftoff_velocity: 0
provenance:
  command: rcbf gait library --clearance-floor 0.06 --descent-rate 0.1 --speed-min 0.3 --friction 0.5 --torso-max 0.6 --reach-r1 0.5 --step-first 0.3 --step-spacing 0.05 --step-count 8 --max-seconds 60 --height-min -0.2 --height-max 0.2 --height-spacing 0.05 --out gaits/heights_grid --loads 0,5,10,15,20 (load 10 kg) (step 0.4 m, height 0.2 m, degree 5, started from rabbit_0.40_+0.10.yaml)
  rcbf_version: 0.1.0
  git: 1323ce1-dirty
  date: 2026-12-22T11:13:58Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 1.05299e+10
  max_constraint_violation: 228.67
  feasible: false
  evaluations: 1077
  seconds: 0.214043
  nlopt_status: "stopped: nlopt roundoff-limited"
  settings.step_length: 0.4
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
  constraint.periodicity: -1.46856
  constraint.eigenvalue: -0.374274
  constraint.phase_velocity: 228.67
  constraint.torque_q31: -0.0202803
  constraint.torque_q32: -0.518282
  constraint.torque_q41: -0.690467
  constraint.torque_q42: -0.980014
  constraint.normal_force: -0.205991
  constraint.friction+: -0.424761
  constraint.friction-: 0.437421
  constraint.torso: -0.192711
  constraint.reach: -0.00650034
  constraint.clearance: 0.263418
  constraint.corner_current_back: -4.56809
  constraint.corner_target_near: -2.53433
  constraint.clearance_mid: -3.22805
  constraint.swing_descent: -26.2412
  constraint.impact_friction+: -0.422534
  constraint.impact_friction-: -0.574572
  constraint.liftoff: -0.215309
  constraint.speed_min: 0.999997
