format: rcbf-gait-1
model:
  file: models/rabbit.yaml
  load_mass: 15
  load_position: 0.23999999999999999
  rotor_inertia: false
  femur_length: 0.40000000000000002
  tibia_length: 0.40000000000000002
phase:
  theta_plus: -0.6290525952092122
  theta_minus: 0.30584015922610636
bezier:
  degree: 5
  coefficients:
    q31: [-1.5827099118650187, -2.5046415199386898, -0.246472155628495, -0.055141571760454221, 0.081510145363849359, -0.16515932378986459]
    q32: [-0.16515932378986459, -0.70297076756313848, 1.4973191653958187, -1.5, -1.5, -1.5827099118650187]
    q41: [1.0333238331534373, 1.811913479563307, 1.7016857298268739e-09, 8.6518789528533535e-10, 4.978778223030389e-10, 0.068008165873766166]
    q42: [0.068008165873766166, 0.21217456675407326, 1.7999999995745537, 1.7999999997874196, 1.5369997679085572, 1.0333238331534373]
properties:
  dtheta_plus: 0.16909830211702223
  step_length: 0.64999999999999991
  step_height: 0.20000000000000001
  step_duration: 917753.17805515009
  speed: 7.0825142918866553e-07
  max_abs_torque: 76.045961493923642
  min_normal_force_mg: 0.75005766513413552
  max_friction_ratio: 0.42238254676636444
  swing_clearance_mid: 0.25718479013167705
  cost_of_transport: 0.61616225651909518
  torque_cost: 3149003409.2409763
  zero_dynamics_eigenvalue: 0.32689808460302727
  impact_friction_ratio: 0.40275347113609522
  liftoff_velocity: 0.01367187797590317
provenance:
  command: rcbf gait library --clearance-floor 0.06 --descent-rate 0.1 --speed-min 0.3 --friction 0.5 --torso-max 0.6 --step-first 0.35 --step-spacing 0.05 --step-count 7 --max-seconds 60 --height-min -0.2 --height-max 0.2 --height-spacing 0.05 --out gaits/heights_grid/m15 (step 0.65 m, height 0.2 m, degree 5, started from rabbit_0.65_+0.10.yaml)
  rcbf_version: 0.1.0
  git: 5f7d850-dirty
  date: 2026-12-22T10:33:36Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 1.08222e+09
  max_constraint_violation: 22.3603
  feasible: false
  evaluations: 763
  seconds: 0.147778
  nlopt_status: 3
  settings.step_length: 0.65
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
  constraint.periodicity: -0.64657
  constraint.eigenvalue: -0.573102
  constraint.phase_velocity: 22.3603
  constraint.torque_q31: -0.275051
  constraint.torque_q32: -0.797
  constraint.torque_q41: -0.089907
  constraint.torque_q42: -0.969966
  constraint.normal_force: -0.532316
  constraint.friction+: -0.245988
  constraint.friction-: 0.113304
  constraint.torso: 0.07635
  constraint.clearance: 0.205986
  constraint.corner_current_back: -4.09607
  constraint.corner_target_near: 2.1595e-07
  constraint.clearance_mid: -4.1437
  constraint.swing_descent: -7.1832
  constraint.impact_friction+: -0.837388
  constraint.impact_friction-: -0.0902052
  constraint.liftoff: -0.0509302
  constraint.speed_min: 0.999996
