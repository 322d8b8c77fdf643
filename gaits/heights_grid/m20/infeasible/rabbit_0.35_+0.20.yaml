format: rcbf-gait-1
model:
  file: models/rabbit.yaml
  load_mass: 20
  load_position: 0.23999999999999999
  rotor_inertia: false
  femur_length: 0.40000000000000002
  tibia_length: 0.40000000000000002
phase:
  theta_plus: -0.46983474866837638
  theta_minus: 0.064661009346599574
bezier:
  degree: 5
  coefficients:
    q31: [-1.1963235376088044, -1.9028084914742149, -0.012316670632436655, -0.016701570861184869, 0.4102802589962154, -0.21710133027493056]
    q32: [-0.21710133027493056, -1.00064601372769, 1.5, 0.041884394826894322, -1.4999999999990066, -1.1963235376088044]
    q41: [1.2000012, 1.4028458309386505, 2.2743395708402225e-13, 7.1579027427493003e-14, 7.0551420608411242e-14, 0.31054830136220396]
    q42: [0.31054830136220396, 0.66495889183978052, 1.7999999999999519, 1.7999999999999654, 1.7999999999999785, 1.2000012]
properties:
  dtheta_plus: 0
  step_length: 0.34999999999999992
  step_height: 0.20000000000000001
  step_duration: 534495.75801497581
  speed: 6.5482278343955242e-07
  max_abs_torque: 86.10750846090454
  min_normal_force_mg: 0.26918984977083066
  max_friction_ratio: 0.45322002245707205
  swing_clearance_mid: 0.37036357838533146
  cost_of_transport: 1.4506473508619173
  torque_cost: 5434096741.8872776
  zero_dynamics_eigenvalue: 0.51925392330831377
  impact_friction_ratio: 0.26456473922230278
  liftoff_velocity: 0
provenance:
  command: rcbf gait library --clearance-floor 0.06 --descent-rate 0.1 --speed-min 0.3 --friction 0.5 --torso-max 0.6 --reach-r1 0.5 --step-first 0.35 --step-spacing 0.05 --step-count 7 --max-seconds 60 --height-min -0.2 --height-max 0.2 --height-spacing 0.05 --out gaits/heights_grid/m20 --fallback gaits/heights_grid/m15 (step 0.35 m, height 0.2 m, degree 5, started from rabbit_0.35_+0.10.yaml)
  rcbf_version: 0.1.0
  git: 62c4aaf-dirty
  date: 2026-12-22T10:59:01Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 4.30817e+09
  max_constraint_violation: 116.507
  feasible: false
  evaluations: 145
  seconds: 0.0451802
  nlopt_status: "stopped: nlopt roundoff-limited"
  settings.step_length: 0.35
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
  constraint.periodicity: -1.8242
  constraint.eigenvalue: -0.380746
  constraint.phase_velocity: 116.507
  constraint.torque_q31: -0.823304
  constraint.torque_q32: -0.885588
  constraint.torque_q41: -0.420928
  constraint.torque_q42: -0.982787
  constraint.normal_force: -0.0700082
  constraint.friction+: -0.106877
  constraint.friction-: -0.0327608
  constraint.torso: -0.425315
  constraint.reach: -0.0611116
  constraint.clearance: 0.266385
  constraint.corner_current_back: -4.71541
  constraint.corner_target_near: -1.21509
  constraint.clearance_mid: -6.40727
  constraint.swing_descent: -28.9012
  constraint.impact_friction+: -0.227604
  constraint.impact_friction-: -0.739135
  constraint.liftoff: -0.147584
  constraint.speed_min: 0.999998
