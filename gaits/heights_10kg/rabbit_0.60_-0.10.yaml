format: rcbf-gait-1
model:
  file: models/rabbit.yaml
  load_mass: 10
  load_position: 0.23999999999999999
  rotor_inertia: false
  femur_length: 0.40000000000000002
  tibia_length: 0.40000000000000002
phase:
  theta_plus: -0.22622189485128866
  theta_minus: 0.55610087261074348
bezier:
  degree: 5
  coefficients:
    q31: [-0.26590864440252004, -0.038301782379467714, 0.092680130127789251, 0.15684790328898288, 0.36603945733358861, 0.51413659392613464]
    q32: [0.51413659392613464, 0.41582410675053982, -0.10007090998041858, -0.79721232549143606, -0.67459600683745846, -0.26590864440252004]
    q41: [0.14895230303963874, -0.019315767691172936, 1.1990995448025901e-17, 0, 3.8766484361248461e-15, 0.15350736130639364]
    q42: [0.15350736130639364, 0.55045688285780092, 1.7999999999999552, 1.8, 1.2633425089018457, 0.14895230303963874]
properties:
  dtheta_plus: 1.237453710741786
  step_length: 0.59999999999999998
  step_height: -0.10000000000000001
  step_duration: 0.68813973410604612
  speed: 0.87191593547414115
  max_abs_torque: 23.354318395801446
  min_normal_force_mg: 0.32234512451700009
  max_friction_ratio: 0.50002701712895947
  swing_clearance_mid: 0.23482379324667857
  cost_of_transport: 0.15695907341103718
  torque_cost: 101.78825641052963
  zero_dynamics_eigenvalue: 0.39179271948174266
  impact_friction_ratio: 0.34287483022174825
  liftoff_velocity: 0.71862444393417535
provenance:
  command: rcbf gait library --clearance-floor 0.06 --descent-rate 0.1 --friction 0.5 --torso-max 0.6 --step-first 0.3 --step-spacing 0.05 --step-count 8 --max-seconds 60 --height-min -0.2 --height-max 0.2 --height-spacing 0.05 --out /tmp/heights_t6 (step 0.6 m, height -0.1 m, degree 5, started from rabbit_0.60_-0.05.yaml)
  rcbf_version: 0.1.0
  git: e2a947f-dirty
  date: 2026-12-22T08:27:59Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 101.788
  max_constraint_violation: 8.74246e-06
  feasible: true
  evaluations: 613
  seconds: 0.0997412
  nlopt_status: 3
  settings.step_length: 0.6
  settings.step_height: -0.1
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
  constraint.periodicity: 7.10298e-07
  constraint.eigenvalue: -0.508207
  constraint.phase_velocity: -15.5751
  constraint.torque_q31: -0.994998
  constraint.torque_q32: -0.994437
  constraint.torque_q41: -0.999161
  constraint.torque_q42: -0.975759
  constraint.normal_force: -0.122345
  constraint.friction+: 8.74246e-06
  constraint.friction-: -0.322354
  constraint.torso: -0.942018
  constraint.clearance: 9.7242e-07
  constraint.corner_previous_front: -0.332453
  constraint.corner_current_front: -3.45647
  constraint.clearance_mid: -3.69648
  constraint.swing_descent: -3.05146
  constraint.impact_friction+: -0.79731
  constraint.impact_friction-: -0.148631
  constraint.liftoff: -0.305743
