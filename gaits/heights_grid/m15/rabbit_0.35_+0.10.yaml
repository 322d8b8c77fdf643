format: rcbf-gait-1
model:
  file: models/rabbit.yaml
  load_mass: 15
  load_position: 0.23999999999999999
  rotor_inertia: false
  femur_length: 0.40000000000000002
  tibia_length: 0.40000000000000002
phase:
  theta_plus: -0.2936225297868183
  theta_minus: 0.18709229372832481
bezier:
  degree: 5
  coefficients:
    q31: [-1.1457221411388478, -1.6911141351637562, -0.66833095949370391, -0.10278903844663044, 0.047941489003244811, -0.34853421583672684]
    q32: [-0.34853421583672684, -1.0301074181221437, 1.5, -1.2948182341005379, -1.4999970000014999, -1.1457221411388478]
    q41: [0.99267457407904958, 1.2200951147340779, 0, 6.8320406976110984e-17, 8.2691591475701071e-20, 0.3597283705050936]
    q42: [0.3597283705050936, 0.86832948194920712, 1.8, 0.50363063000066211, 1.8, 0.99267457407904958]
properties:
  dtheta_plus: 0.35650626207857095
  step_length: 0.35000000000000003
  step_height: 0.10000000000000001
  step_duration: 1.1666666034550244
  speed: 0.30000001625442319
  max_abs_torque: 112.2879894641209
  min_normal_force_mg: 1.014399317965045
  max_friction_ratio: 0.29526670028039487
  swing_clearance_mid: 0.2395602857185169
  cost_of_transport: 0.94633760944481282
  torque_cost: 11468.75039184325
  zero_dynamics_eigenvalue: 0.51084469896206164
  impact_friction_ratio: 0.19101055333084102
  liftoff_velocity: 0.10601158973219285
provenance:
  command: rcbf gait library --clearance-floor 0.06 --descent-rate 0.1 --speed-min 0.3 --friction 0.5 --torso-max 0.6 --reach-r1 0.5 --step-first 0.35 --step-spacing 0.05 --step-count 7 --max-seconds 60 --height-min -0.2 --height-max 0.2 --height-spacing 0.05 --out gaits/heights_grid/m15 --fallback gaits/heights_grid/m10 (step 0.35 m, height 0.1 m, degree 5, started from rabbit_0.35_+0.05.yaml)
  rcbf_version: 0.1.0
  git: 62c4aaf-dirty
  date: 2026-12-22T10:58:24Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 11468.7
  max_constraint_violation: 1.7462e-06
  feasible: true
  evaluations: 3595
  seconds: 0.598465
  nlopt_status: 3
  settings.step_length: 0.35
  settings.step_height: 0.1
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
  constraint.periodicity: 2.3434e-07
  constraint.eigenvalue: -0.389155
  constraint.phase_velocity: -1.67706
  constraint.torque_q31: -0.81924
  constraint.torque_q32: -0.832793
  constraint.torque_q41: -0.439618
  constraint.torque_q42: -0.975455
  constraint.normal_force: -0.814399
  constraint.friction+: -0.403796
  constraint.friction-: -0.376358
  constraint.torso: -2.29457e-07
  constraint.reach: -1.08304e-05
  constraint.clearance: 3.56512e-07
  constraint.corner_current_back: -2.46186
  constraint.corner_target_near: -1.51595
  constraint.clearance_mid: -3.79121
  constraint.swing_descent: -23.9825
  constraint.impact_friction+: -0.303502
  constraint.impact_friction-: -0.67874
  constraint.liftoff: -0.205909
  constraint.speed_min: 1.7462e-06
