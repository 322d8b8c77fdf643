format: rcbf-gait-1
model:
  file: models/rabbit.yaml
  load_mass: 5
  load_position: 0.23999999999999999
  rotor_inertia: false
  femur_length: 0.40000000000000002
  tibia_length: 0.40000000000000002
phase:
  theta_plus: -0.25951307706123039
  theta_minus: 0.31547199610188015
bezier:
  degree: 5
  coefficients:
    q31: [-0.57503309757523335, -0.37620959205627902, -0.11681161682938797, 0.025969478025318505, 0.020015879434566893, 0.15888986301659408]
    q32: [0.15888986301659408, 0.14414982842920376, -0.16070255232016875, -0.8676508717420105, -1.0902319415414008, -0.57503309757523335]
    q41: [0.36601957343604341, 0.13355663234775861, 0, 0.022488076244392422, 3.2557828910087169e-20, 0.048143798578609641]
    q42: [0.048143798578609641, 0.1887490553904666, 1.664687610046123, 1.8, 1.6656516423327006, 0.36601957343604341]
properties:
  dtheta_plus: 0.95916141039148306
  step_length: 0.4499999999999999
  step_duration: 0.91363249181106143
  speed: 0.49253940072553765
  max_abs_torque: 36.288317669191073
  min_normal_force_mg: 0.77231067443050916
  max_friction_ratio: 0.39737656944962885
  swing_clearance_mid: 0.21421631334224445
  cost_of_transport: 0.23242936248807217
  torque_cost: 281.4332713374589
  zero_dynamics_eigenvalue: 0.56011087214116762
  impact_friction_ratio: 0.36619319993026295
  liftoff_velocity: 0.52283328545556507
provenance:
  command: rcbf gait library --clearance-floor 0.06 --descent-rate 0.1 --speed-min 0.3 --friction 0.5 --torso-max 0.6 --reach-r1 0.5 --step-first 0.3 --step-spacing 0.05 --step-count 8 --max-seconds 60 --height-min -0.2 --height-max 0.2 --height-spacing 0.05 --out gaits/heights_grid --loads 0,5,10,15,20 (load 5 kg) (step 0.45 m, degree 5, built-in initial guess)
  rcbf_version: 0.1.0
  git: 1323ce1-dirty
  date: 2026-12-22T11:14:10Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 281.432
  max_constraint_violation: 3.57369e-06
  feasible: true
  evaluations: 4865
  seconds: 0.749755
  nlopt_status: 3
  settings.step_length: 0.45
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
  constraint.periodicity: -3.57369e-06
  constraint.eigenvalue: -0.339889
  constraint.phase_velocity: -3.13156
  constraint.torque_q31: -0.982713
  constraint.torque_q32: -0.991221
  constraint.torque_q41: -0.99613
  constraint.torque_q42: -0.941473
  constraint.normal_force: -0.57231
  constraint.friction+: -0.0792568
  constraint.friction-: -0.314873
  constraint.torso: -0.763563
  constraint.reach: -0.4
  constraint.clearance: -0.0851438
  constraint.clearance_mid: -3.28433
  constraint.swing_descent: -6.26656
  constraint.impact_friction+: -0.813373
  constraint.impact_friction-: -0.125647
  constraint.liftoff: -0.360908
  constraint.speed_min: -0.641818
