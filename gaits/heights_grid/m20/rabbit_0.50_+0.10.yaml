format: rcbf-gait-1
model:
  file: models/rabbit.yaml
  load_mass: 20
  load_position: 0.23999999999999999
  rotor_inertia: false
  femur_length: 0.40000000000000002
  tibia_length: 0.40000000000000002
phase:
  theta_plus: -0.38557728277045716
  theta_minus: 0.29173549171229946
bezier:
  degree: 5
  coefficients:
    q31: [-1.2021592825171989, -1.7787960938346019, -0.6794534487709375, 0.30585576891634947, 0.14008984002483288, -0.11163158765251874]
    q32: [-0.11163158765251874, -0.61976910018910503, 1.4288276084913596, -1.4182784918904385, -1.5, -1.2021592825171989]
    q41: [0.91218919502770135, 1.1990639878117235, 5.7571770633690726e-22, 0, 1.8561932945689941e-21, 0.085759354263854157]
    q42: [0.085759354263854157, 0.23848759182160734, 1.8, 1.6946450554574866, 1.8, 0.91218919502770135]
properties:
  dtheta_plus: 0.57008586929412308
  step_length: 0.49999999999999983
  step_height: 0.10000000000000001
  step_duration: 1.4678882967242344
  speed: 0.34062537395782005
  max_abs_torque: 116.45835232355242
  min_normal_force_mg: 1.2456347684155382
  max_friction_ratio: 0.37223189382244642
  swing_clearance_mid: 0.30161936184914917
  cost_of_transport: 0.6713723946339506
  torque_cost: 8427.5333492445006
  zero_dynamics_eigenvalue: 0.50353693219658147
  impact_friction_ratio: 0.014280265509932158
  liftoff_velocity: 0.099894874047777887
provenance:
  command: rcbf gait library --clearance-floor 0.06 --descent-rate 0.1 --speed-min 0.3 --friction 0.5 --torso-max 0.6 --step-first 0.35 --step-spacing 0.05 --step-count 7 --max-seconds 60 --height-min -0.2 --height-max 0.2 --height-spacing 0.05 --out gaits/heights_grid/m20 (step 0.5 m, height 0.1 m, degree 5, started from rabbit_0.50_+0.05.yaml)
  rcbf_version: 0.1.0
  git: 5f7d850-dirty
  date: 2026-12-22T10:33:48Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 8427.53
  max_constraint_violation: 1.72495e-06
  feasible: true
  evaluations: 4536
  seconds: 0.761356
  nlopt_status: 3
  settings.step_length: 0.5
  settings.step_height: 0.1
  settings.stone_width: 0.05
  settings.corner_clearance: 0.02
  settings.speed: free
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
  constraint.periodicity: -1.72495e-06
  constraint.eigenvalue: -0.396463
  constraint.phase_velocity: -0.601179
  constraint.torque_q31: -0.712683
  constraint.torque_q32: -0.75398
  constraint.torque_q41: -0.397218
  constraint.torque_q42: -0.965543
  constraint.normal_force: -1.04563
  constraint.friction+: -0.337459
  constraint.friction-: -0.267711
  constraint.torso: 2.29696e-11
  constraint.clearance: -3.36925e-12
  constraint.corner_current_back: -4.3406
  constraint.corner_target_near: -1.30696
  constraint.clearance_mid: -5.03239
  constraint.swing_descent: -16.0546
  constraint.impact_friction+: -0.514228
  constraint.impact_friction-: -0.48567
  constraint.liftoff: -0.128767
  constraint.speed_min: -0.135451
