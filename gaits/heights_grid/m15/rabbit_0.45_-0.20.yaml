format: rcbf-gait-1
model:
  file: models/rabbit.yaml
  load_mass: 15
  load_position: 0.23999999999999999
  rotor_inertia: false
  femur_length: 0.40000000000000002
  tibia_length: 0.40000000000000002
phase:
  theta_plus: -0.10537008085146848
  theta_minus: 0.55213932763149587
bezier:
  degree: 5
  coefficients:
    q31: [-0.045616152385259498, 0.1682056262605966, -0.04129110872408838, 0.33077675634561116, 0.18077100186971723, 0.16106791960581185]
    q32: [0.16106791960581185, 0.018206545215626702, -0.80324393599354416, -0.36097973804623107, -0.33285723331514999, -0.045616152385259498]
    q41: [0.12028586398028938, -0.16639285441262525, 0, 0.26508020597665705, 0.73410271553288686, 1.0219365369640754]
    q42: [1.0219365369640754, 1.3901430536297852, 1.8, 1.8, 1.1602841767148353, 0.12028586398028938]
properties:
  dtheta_plus: 0.73502611164888842
  step_length: 0.44999999999999996
  step_height: -0.20000000000000001
  step_duration: 0.68336300751874268
  speed: 0.65850798923682996
  max_abs_torque: 34.839281765163228
  min_normal_force_mg: 0.19908290938220402
  max_friction_ratio: 0.27455940567397119
  swing_clearance_mid: 0.23981642894852132
  cost_of_transport: 0.33422124857735175
  torque_cost: 290.80163170381098
  zero_dynamics_eigenvalue: 0.2282663600419737
  impact_friction_ratio: 0.16802819648689835
  liftoff_velocity: 0.65201015918822747
provenance:
  command: rcbf gait library --clearance-floor 0.06 --descent-rate 0.1 --speed-min 0.3 --friction 0.5 --torso-max 0.6 --reach-r1 0.5 --step-first 0.35 --step-spacing 0.05 --step-count 7 --max-seconds 60 --height-min -0.2 --height-max 0.2 --height-spacing 0.05 --out gaits/heights_grid/m15 --fallback gaits/heights_grid/m10 (step 0.45 m, height -0.2 m, degree 5, started from rabbit_0.45_-0.15.yaml)
  rcbf_version: 0.1.0
  git: 62c4aaf-dirty
  date: 2026-12-22T10:58:29Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 290.801
  max_constraint_violation: 5.27916e-06
  feasible: true
  evaluations: 613
  seconds: 0.109604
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
