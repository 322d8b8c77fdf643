format: rcbf-gait-1
model:
  file: models/rabbit.yaml
  load_mass: 10
  load_position: 0.23999999999999999
  rotor_inertia: false
  femur_length: 0.40000000000000002
  tibia_length: 0.40000000000000002
phase:
  theta_plus: -0.35673775642121519
  theta_minus: 0.089641296109840479
bezier:
  degree: 5
  coefficients:
    q31: [-0.94450215482437183, -1.5326487357124976, 0.078722196335679576, 0.17448769201870742, 0.33272347125350449, -0.16270754052971981]
    q32: [-0.16270754052971981, -0.91507908953211414, 1.1459292226671416, -1.4417653315135477, -1.4999999999990319, -0.94450215482437183]
    q41: [1.1966328148212371, 1.5560515823521102, 0, 0, 0, 0.52580169129404442]
    q42: [0.52580169129404442, 1.2560143561799055, 1.8, 1.8, 1.7999999999997489, 1.1966328148212371]
properties:
  dtheta_plus: 0
  step_length: 0.3000000000000001
  step_height: 0.14999999999999999
  step_duration: 446379.05253105564
  speed: 6.7207454807509899e-07
  max_abs_torque: 81.019768199543975
  min_normal_force_mg: 0.45423250645973995
  max_friction_ratio: 0.37943550325859388
  swing_clearance_mid: 0.25236971550733517
  cost_of_transport: 1.1763299395749329
  torque_cost: 3129069765.9179802
  zero_dynamics_eigenvalue: 0.44733605649671249
  impact_friction_ratio: 0.38103276136128089
  liftoff_velocity: 0
provenance:
  command: rcbf gait library --clearance-floor 0.06 --descent-rate 0.1 --speed-min 0.3 --friction 0.5 --torso-max 0.6 --step-first 0.3 --step-spacing 0.05 --step-count 8 --max-seconds 60 --height-min -0.2 --height-max 0.2 --height-spacing 0.05 --out gaits/heights_grid/m10 (step 0.3 m, height 0.15 m, degree 5, started from rabbit_0.30_+0.10.yaml)
  rcbf_version: 0.1.0
  git: 5f7d850-dirty
  date: 2026-12-22T10:32:47Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 2.1322e+09
  max_constraint_violation: 35.3302
  feasible: false
  evaluations: 1159
  seconds: 0.321511
  nlopt_status: "stopped: nlopt roundoff-limited"
  settings.step_length: 0.3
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
  constraint.periodicity: -1.13413
  constraint.eigenvalue: -0.452664
  constraint.phase_velocity: 35.3302
  constraint.torque_q31: -0.899062
  constraint.torque_q32: -0.943813
  constraint.torque_q41: -0.394019
  constraint.torque_q42: -0.990772
  constraint.normal_force: -0.266714
  constraint.friction+: -0.306189
  constraint.friction-: -0.0727136
  constraint.torso: -0.628937
  constraint.clearance: 0.12579
  constraint.corner_current_back: -4.94148
  constraint.corner_target_near: -3.10723
  constraint.clearance_mid: -4.04739
  constraint.swing_descent: -34.9417
  constraint.impact_friction+: -0.11117
  constraint.impact_friction-: -0.823292
  constraint.liftoff: -0.211651
  constraint.speed_min: 0.999997
