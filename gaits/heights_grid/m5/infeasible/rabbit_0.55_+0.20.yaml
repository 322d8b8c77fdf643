format: rcbf-gait-1
model:
  file: models/rabbit.yaml
  load_mass: 5
  load_position: 0.23999999999999999
  rotor_inertia: false
  femur_length: 0.40000000000000002
  tibia_length: 0.40000000000000002
phase:
  theta_plus: -0.59382242317515344
  theta_minus: 0.19699408705120566
bezier:
  degree: 5
  coefficients:
    q31: [-1.4131772335464596, -2.5127024341794595, -0.037443033334235348, -0.50539142928916936, 0.39911465833677606, -0.18545625244218936]
    q32: [-0.18545625244218936, -1.2040635654286942, 1.213910843345932, -1.4999999995406501, -1.5, -1.4131772335464596]
    q41: [0.99190218588204315, 1.3558179772510757, 0, 7.9812254027977758e-11, 5.4097685359133507e-10, 0.11809324412622069]
    q42: [0.11809324412622069, 0.32860438105479606, 1.8, 1.7999999996018941, 1.7999999992620395, 0.99190218588204315]
properties:
  dtheta_plus: 0
  step_length: 0.55000000000000004
  step_height: 0.20000000000000001
  step_duration: 790816.51022636076
  speed: 6.9548370941644834e-07
  max_abs_torque: 55.466689865466336
  min_normal_force_mg: 0.63282189488216123
  max_friction_ratio: 0.41257880751755754
  swing_clearance_mid: 0.24016033952931506
  cost_of_transport: 0.57680184926204081
  torque_cost: 2063842103.3864467
  zero_dynamics_eigenvalue: 0.39754571674560646
  impact_friction_ratio: 0.093546198751310386
  liftoff_velocity: 0
provenance:
  command: rcbf gait library --clearance-floor 0.06 --descent-rate 0.1 --speed-min 0.3 --friction 0.5 --torso-max 0.6 --reach-r1 0.5 --step-first 0.3 --step-spacing 0.05 --step-count 8 --max-seconds 60 --height-min -0.2 --height-max 0.2 --height-spacing 0.05 --out gaits/heights_grid --loads 0,5,10,15,20 (load 5 kg) (step 0.55 m, height 0.2 m, degree 5, started from rabbit_0.55_+0.10.yaml)
  rcbf_version: 0.1.0
  git: 1323ce1-dirty
  date: 2026-12-22T11:14:24Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 3.67826e+08
  max_constraint_violation: 10.4939
  feasible: false
  evaluations: 1314
  seconds: 0.233247
  nlopt_status: "stopped: nlopt roundoff-limited"
  settings.step_length: 0.55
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
  constraint.periodicity: -0.79885
  constraint.eigenvalue: -0.502454
  constraint.phase_velocity: 10.4939
  constraint.torque_q31: 0.0103228
  constraint.torque_q32: -0.788229
  constraint.torque_q41: -0.626796
  constraint.torque_q42: -0.972359
  constraint.normal_force: -0.162211
  constraint.friction+: -0.0168542
  constraint.friction-: 0.0223701
  constraint.torso: 0.110498
  constraint.reach: -0.4
  constraint.clearance: 0.201588
  constraint.corner_current_back: -4.56699
  constraint.corner_target_near: -0.930298
  constraint.clearance_mid: -3.80321
  constraint.swing_descent: -17.9182
  constraint.impact_friction+: -0.590966
  constraint.impact_friction-: -0.404687
  constraint.liftoff: -0.155558
  constraint.speed_min: 0.999994
