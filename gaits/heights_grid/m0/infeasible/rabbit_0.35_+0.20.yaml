format: rcbf-gait-1
model:
  file: models/rabbit.yaml
  load_mass: 0
  rotor_inertia: false
  femur_length: 0.40000000000000002
  tibia_length: 0.40000000000000002
phase:
  theta_plus: -0.57078052457794104
  theta_minus: -0.032689417914883945
bezier:
  degree: 5
  coefficients:
    q31: [-0.92505136262708254, -1.8203002872343461, -0.11667694050896803, 0.39850088099023651, 0.68316930309789115, -0.060215816465379962]
    q32: [-0.060215816465379962, -1.1639437664053947, -0.18959849648511468, -1.0582052853366652, -1.49999999999997, -0.92505136262708254]
    q41: [1.0346329313113412, 1.130792746627471, 3.1164320938893202e-13, 0.32169749227026323, 0, 0.38114405231405052]
    q42: [0.38114405231405052, 0.85962475303381958, 1.7999999999999723, 1.7999999999999596, 1.7999999999999845, 1.0346329313113412]
properties:
  dtheta_plus: 0
  step_length: 0.35000000000000003
  step_height: 0.20000000000000001
  step_duration: 538091.10666305944
  speed: 6.504474719355698e-07
  max_abs_torque: 471.007798814745
  min_normal_force_mg: -1.0804013813482354
  max_friction_ratio: 74.564059443357692
  swing_clearance_mid: 0.23376738947178755
  cost_of_transport: 4.1763781596424874
  torque_cost: 73806348807.677872
  zero_dynamics_eigenvalue: 0.50900616337388815
  impact_friction_ratio: 0.15713714422825481
  liftoff_velocity: 0
provenance:
  command: rcbf gait library --clearance-floor 0.06 --descent-rate 0.1 --speed-min 0.3 --friction 0.5 --torso-max 0.6 --step-first 0.3 --step-spacing 0.05 --step-count 8 --max-seconds 60 --height-min -0.2 --height-max 0.2 --height-spacing 0.05 --out gaits/heights_grid/m0 (step 0.35 m, height 0.2 m, degree 5, started from rabbit_0.35_+0.10.yaml)
  rcbf_version: 0.1.0
  git: 5f7d850-dirty
  date: 2026-12-22T10:31:46Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 7.35668e+10
  max_constraint_violation: 1875.21
  feasible: false
  evaluations: 857
  seconds: 0.218459
  nlopt_status: 3
  settings.step_length: 0.35
  settings.step_height: 0.2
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
  constraint.periodicity: -1.88329
  constraint.eigenvalue: -0.390994
  constraint.phase_velocity: 1875.21
  constraint.torque_q31: 8.6332
  constraint.torque_q32: 2.27547
  constraint.torque_q41: 0.776322
  constraint.torque_q42: -0.901221
  constraint.normal_force: 1.27562
  constraint.friction+: -0.410505
  constraint.friction-: 2.00395
  constraint.torso: -0.0207629
  constraint.clearance: 0.181709
  constraint.corner_current_back: -4.2506
  constraint.corner_target_near: -4.56264
  constraint.clearance_mid: -3.67535
  constraint.swing_descent: -43.0297
  constraint.impact_friction+: -0.338707
  constraint.impact_friction-: -0.649171
  constraint.liftoff: -0.394816
  constraint.speed_min: 0.999998
