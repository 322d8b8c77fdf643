format: rcbf-gait-1
model:
  file: models/rabbit.yaml
  load_mass: 0
  rotor_inertia: false
  femur_length: 0.40000000000000002
  tibia_length: 0.40000000000000002
phase:
  theta_plus: -0.51226471213421587
  theta_minus: 0.42272363122302853
bezier:
  degree: 5
  coefficients:
    q31: [-1.2773055332770027, -2.0671923591603711, -1.0536481446494161, 1.2135548658484807, 0.16736400783425137, 0.15206194706100878]
    q32: [0.15206194706100878, 0.08419379274108435, 0.57212682036152473, -1.5, -1.1095646323274544, -1.2773055332770027]
    q41: [1.2, 1.4180086316583345, 0, 0.0034795172244109921, 1.6864760416830507, 0.21124172603846583]
    q42: [0.21124172603846583, -1.1036466079493921, 1.8, 0.94710178888886754, 1.7882340707790201, 1.2]
properties:
  dtheta_plus: 0.93971634689268024
  step_length: 0.65000000000000036
  step_height: 0.14999999999999999
  step_duration: 1.251396045547513
  speed: 0.5194198929369408
  max_abs_torque: 112.45453027989245
  min_normal_force_mg: 0.26318390847833445
  max_friction_ratio: 0.50000018625408127
  swing_clearance_mid: 0.071068484525011799
  cost_of_transport: 0.85896795161272277
  torque_cost: 8563.629502038315
  zero_dynamics_eigenvalue: 0.5913458376116647
  impact_friction_ratio: 0.097647041475164814
  liftoff_velocity: 0.06815263112164717
provenance:
  command: rcbf gait library --clearance-floor 0.06 --descent-rate 0.1 --speed-min 0.3 --friction 0.5 --torso-max 0.6 --step-first 0.3 --step-spacing 0.05 --step-count 8 --max-seconds 60 --height-min -0.2 --height-max 0.2 --height-spacing 0.05 --out gaits/heights_grid/m0 (step 0.65 m, height 0.15 m, degree 5, started from rabbit_0.65_+0.10.yaml)
  rcbf_version: 0.1.0
  git: 5f7d850-dirty
  date: 2026-12-22T10:32:08Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 8563.59
  max_constraint_violation: 1.81689e-06
  feasible: true
  evaluations: 5303
  seconds: 1.30323
  nlopt_status: 3
  settings.step_length: 0.65
  settings.step_height: 0.15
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
  constraint.periodicity: -1.71141e-06
  constraint.eigenvalue: -0.308654
  constraint.phase_velocity: -5.14004
  constraint.torque_q31: -0.666584
  constraint.torque_q32: -0.818545
  constraint.torque_q41: -0.437952
  constraint.torque_q42: -0.940818
  constraint.normal_force: -0.0631823
  constraint.friction+: -0.187125
  constraint.friction-: 1.81689e-06
  constraint.torso: -1.7244e-12
  constraint.clearance: 2.34257e-13
  constraint.corner_current_back: -1.08264
  constraint.corner_target_near: -3.3957
  constraint.clearance_mid: -0.42137
  constraint.swing_descent: -13.6961
  constraint.impact_friction+: -0.400448
  constraint.impact_friction-: -0.594818
  constraint.liftoff: -0.0807204
  constraint.speed_min: -0.731535
