format: rcbf-gait-1
model:
  file: models/rabbit.yaml
  load_mass: 0
  rotor_inertia: false
  femur_length: 0.40000000000000002
  tibia_length: 0.40000000000000002
phase:
  theta_plus: -0.32313266475940361
  theta_minus: 0.26399370580305004
bezier:
  degree: 5
  coefficients:
    q31: [-1.0250799443237302, -1.0913057592317257, -0.65877763146410517, 0.46912494563081025, -0.17440032181987875, -0.17447712667899509]
    q32: [-0.17447712667899509, -0.36813866406215046, -0.73388103333262478, -0.68461196592622608, -1.5, -1.0250799443237302]
    q41: [0.63011248245990492, 0.61496734351913551, 9.6928339625119732e-16, 1.0749259334880927e-19, 1.3596809960935516e-16, 0.10315958829534194]
    q42: [0.10315958829534194, 0.29734644768345064, 1.8, 1.8, 1.8, 0.63011248245990492]
properties:
  dtheta_plus: 0.78521913916633379
  step_length: 0.45000000000000001
  step_height: 0.050000000000000003
  step_duration: 1.1385830233004191
  speed: 0.39522809561623506
  max_abs_torque: 38.085180497844135
  min_normal_force_mg: 0.51110392079171729
  max_friction_ratio: 0.51994136644295097
  swing_clearance_mid: 0.21487494876068325
  cost_of_transport: 0.25755468356536443
  torque_cost: 988.6356853691243
  zero_dynamics_eigenvalue: 0.48834870159261989
  impact_friction_ratio: 0.24143711272312302
  liftoff_velocity: 0.35936099770905683
provenance:
  command: rcbf gait library --clearance-floor 0.06 --descent-rate 0.1 --step-first 0.3 --step-spacing 0.05 --step-count 8 --max-seconds 60 --height-min -0.2 --height-max 0.2 --height-spacing 0.05 --out gaits/heights (step 0.45 m, height 0.05 m, degree 5, started from rabbit_0.45.yaml)
  rcbf_version: 0.1.0
  git: 90ac1b8-dirty
  date: 2026-12-22T07:15:52Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 988.633
  max_constraint_violation: 2.71816e-06
  feasible: true
  evaluations: 597
  seconds: 0.0917152
  nlopt_status: 3
  settings.step_length: 0.45
  settings.step_height: 0.05
  settings.stone_width: 0.05
  settings.corner_clearance: 0.02
  settings.speed: free
  settings.degree: 5
  settings.torque_limit: 150
  settings.min_normal_fraction: 0.2
  settings.friction: 0.6
  settings.clearance_mid: 0.05
  settings.clearance_floor: 0.06
  settings.max_eigenvalue: 0.9
  settings.samples: 26
  settings.steps: 100
  settings.final_steps: 400
  settings.final_samples: 201
  constraint.periodicity: -2.71816e-06
  constraint.eigenvalue: -0.411651
  constraint.phase_velocity: -2.01188
  constraint.torque_q31: -0.935702
  constraint.torque_q32: -0.942929
  constraint.torque_q41: -0.947359
  constraint.torque_q42: -0.977937
  constraint.normal_force: -0.311103
  constraint.friction+: -0.0409177
  constraint.friction-: -0.427011
  constraint.clearance: -1.11559e-09
  constraint.corner_current_back: -4.23472
  constraint.corner_target_near: -0.0684872
  constraint.clearance_mid: -3.2975
  constraint.swing_descent: -12.0621
  constraint.impact_friction+: -0.817935
  constraint.impact_friction-: -0.348548
  constraint.liftoff: -0.318389
