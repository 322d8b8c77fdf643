format: rcbf-gait-1
model:
  file: models/rabbit.yaml
  load_mass: 10
  load_position: 0.23999999999999999
  rotor_inertia: false
  femur_length: 0.40000000000000002
  tibia_length: 0.40000000000000002
phase:
  theta_plus: -0.17469731037822259
  theta_minus: 0.62738887370373475
bezier:
  degree: 5
  coefficients:
    q31: [-0.17537444112000433, 0.05860309799873753, 0.13772780531230361, 0.2451142659057782, 0.38575998206010159, 0.50365883322198624]
    q32: [0.50365883322198624, 0.39755056853569981, -0.15816881030614577, -0.74287760723231666, -0.54826493731993076, -0.17537444112000433]
    q41: [0.13208486612047821, -0.036963876839544607, 1.1568111602131231e-16, 1.5500345592729073e-17, 0.18837167269014271, 0.37819068560041175]
    q42: [0.37819068560041175, 0.78576370135509199, 1.8, 1.7999999999999998, 1.2391867147994056, 0.13208486612047821]
properties:
  dtheta_plus: 1.2443290460482654
  step_length: 0.59999999999999987
  step_height: -0.14999999999999999
  step_duration: 0.61451859766339434
  speed: 0.97637403047100768
  max_abs_torque: 33.304599908315268
  min_normal_force_mg: 0.19820582143274126
  max_friction_ratio: 0.48203769980190631
  swing_clearance_mid: 0.23970259922463119
  cost_of_transport: 0.17665082635728951
  torque_cost: 106.90843907282724
  zero_dynamics_eigenvalue: 0.32295158000417251
  impact_friction_ratio: 0.27939924072522815
  liftoff_velocity: 0.78787877239489157
provenance:
  command: rcbf gait library --clearance-floor 0.06 --descent-rate 0.1 --friction 0.5 --torso-max 0.6 --step-first 0.3 --step-spacing 0.05 --step-count 8 --max-seconds 60 --height-min -0.2 --height-max 0.2 --height-spacing 0.05 --out /tmp/heights_t6 (step 0.6 m, height -0.15 m, degree 5, started from rabbit_0.60_-0.10.yaml)
  rcbf_version: 0.1.0
  git: e2a947f-dirty
  date: 2026-12-22T08:27:59Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 106.908
  max_constraint_violation: 6.95767e-06
  feasible: true
  evaluations: 511
  seconds: 0.0855121
  nlopt_status: 3
  settings.step_length: 0.6
  settings.step_height: -0.15
  settings.stone_width: 0.05
  settings.corner_clearance: 0.02
  settings.speed: free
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
  constraint.periodicity: -6.63118e-06
  constraint.eigenvalue: -0.577048
  constraint.phase_velocity: -21.2186
  constraint.torque_q31: -0.996526
  constraint.torque_q32: -0.993977
  constraint.torque_q41: -0.998913
  constraint.torque_q42: -0.950702
  constraint.normal_force: 6.95767e-06
  constraint.friction+: -0.00427326
  constraint.friction-: -0.166302
  constraint.torso: -0.891058
  constraint.clearance: -3.43531e-07
  constraint.corner_previous_front: -0.138163
  constraint.corner_current_front: -3.6432
  constraint.clearance_mid: -3.79405
  constraint.swing_descent: -4.11123
  constraint.impact_friction+: -0.75065
  constraint.impact_friction-: -0.212464
  constraint.liftoff: -0.297465
