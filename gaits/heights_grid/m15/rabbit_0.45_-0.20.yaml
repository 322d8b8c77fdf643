format: rcbf-gait-1
model:
  file: models/rabbit.yaml
  load_mass: 15
  load_position: 0.23999999999999999
  rotor_inertia: false
  femur_length: 0.40000000000000002
  tibia_length: 0.40000000000000002
phase:
  theta_plus: -0.10537008030303199
  theta_minus: 0.55213932813223199
bezier:
  degree: 5
  coefficients:
    q31: [-0.045616151953203066, 0.1682056260550541, -0.041291099876177607, 0.33077675448780741, 0.18077100274953106, 0.16106792075949736]
    q32: [0.16106792075949736, 0.01820654866406296, -0.80324391159346076, -0.36097973670207489, -0.33285723252518756, -0.045616151953203066]
    q41: [0.1202858641689855, -0.16639285278907961, 0, 0.26508020960969875, 0.7341027152651689, 1.0219365356141126]
    q42: [1.0219365356141126, 1.3901430477842922, 1.8, 1.8, 1.1602841798408485, 0.1202858641689855]
properties:
  dtheta_plus: 0.73502611770840787
  step_length: 0.45000000000000001
  step_height: -0.20000000000000001
  step_duration: 0.68336300094386593
  speed: 0.65850799557256789
  max_abs_torque: 34.839282246500034
  min_normal_force_mg: 0.19908290935619305
  max_friction_ratio: 0.2745594059564655
  swing_clearance_mid: 0.23981642983455118
  cost_of_transport: 0.33422124925990238
  torque_cost: 290.80163170262023
  zero_dynamics_eigenvalue: 0.22826636248678145
  impact_friction_ratio: 0.16802819679298303
  liftoff_velocity: 0.65201015961550901
provenance:
  command: rcbf gait library --clearance-floor 0.06 --descent-rate 0.1 --speed-min 0.3 --friction 0.5 --torso-max 0.6 --reach-r1 0.5 --step-first 0.3 --step-spacing 0.05 --step-count 8 --max-seconds 60 --height-min -0.2 --height-max 0.2 --height-spacing 0.05 --out gaits/heights_grid --loads 0,5,10,15,20 (load 15 kg) (step 0.45 m, height -0.2 m, degree 5, started from rabbit_0.45_-0.15.yaml)
  rcbf_version: 0.1.0
  git: 1323ce1-dirty
  date: 2026-12-22T11:14:42Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 290.801
  max_constraint_violation: 5.27916e-06
  feasible: true
  evaluations: 613
  seconds: 0.100761
  nlopt_status: 3
  settings.step_length: 0.45
  settings.step_height: -0.2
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
  constraint.periodicity: -1.75377e-06
  constraint.eigenvalue: -0.671734
  constraint.phase_velocity: -6.8673
  constraint.torque_q31: -0.992924
  constraint.torque_q32: -0.991341
  constraint.torque_q41: -0.988433
  constraint.torque_q42: -0.946054
  constraint.normal_force: 5.27916e-06
  constraint.friction+: -0.0977607
  constraint.friction-: -0.0615795
  constraint.torso: -0.794126
  constraint.reach: -0.4
  constraint.clearance: -1.2128e-06
  constraint.corner_previous_front: -0.0581233
  constraint.corner_current_front: -3.8914
  constraint.clearance_mid: -3.79633
  constraint.swing_descent: -6.75629
  constraint.impact_friction+: -0.658793
  constraint.impact_friction-: -0.327382
  constraint.liftoff: -0.268276
  constraint.speed_min: -1.19503
