format: rcbf-gait-1
model:
  file: models/rabbit.yaml
  load_mass: 5
  load_position: 0.23999999999999999
  rotor_inertia: false
  femur_length: 0.40000000000000002
  tibia_length: 0.40000000000000002
phase:
  theta_plus: -0.39987883605436136
  theta_minus: 0.352084495930508
bezier:
  degree: 5
  coefficients:
    q31: [-1.2141657635689118, -1.9377650894038827, -0.53964186565596584, 0.53204391323837319, 0.33577539448799437, -0.028717072267122612]
    q32: [-0.028717072267122612, -0.68850481116723872, 0.83739875065329017, -1.5, -1.5, -1.2141657635689118]
    q41: [0.9829795694512955, 1.305796628418858, 1.6093625997831706e-20, 0, 0, 0.11600885081745584]
    q42: [0.11600885081745584, 0.31344439719624034, 1.8, 1.7675774393628036, 1.8, 0.9829795694512955]
properties:
  dtheta_plus: 0.6335506765836626
  step_length: 0.55000000000000004
  step_height: 0.10000000000000001
  step_duration: 1.384733383395905
  speed: 0.39718837329622692
  max_abs_torque: 87.943239780851059
  min_normal_force_mg: 0.81228933961143912
  max_friction_ratio: 0.37636276719020401
  swing_clearance_mid: 0.22961679505790381
  cost_of_transport: 0.56539998645873835
  torque_cost: 4858.6620050619895
  zero_dynamics_eigenvalue: 0.43102954568511748
  impact_friction_ratio: 0.083167795249676976
  liftoff_velocity: 0.13139101074495499
provenance:
  command: rcbf gait library --clearance-floor 0.06 --descent-rate 0.1 --speed-min 0.3 --friction 0.5 --torso-max 0.6 --step-first 0.3 --step-spacing 0.05 --step-count 8 --max-seconds 60 --height-min -0.2 --height-max 0.2 --height-spacing 0.05 --out gaits/heights_grid/m5 (step 0.55 m, height 0.1 m, degree 5, started from rabbit_0.55_+0.05.yaml)
  rcbf_version: 0.1.0
  git: 5f7d850-dirty
  date: 2026-12-22T10:32:32Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 4858.65
  max_constraint_violation: 9.63216e-06
  feasible: true
  evaluations: 4284
  seconds: 1.05921
  nlopt_status: 3
  settings.step_length: 0.55
  settings.step_height: 0.1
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
  constraint.periodicity: -9.63216e-06
  constraint.eigenvalue: -0.46897
  constraint.phase_velocity: -1.24994
  constraint.torque_q31: -0.815706
  constraint.torque_q32: -0.868659
  constraint.torque_q41: -0.656261
  constraint.torque_q42: -0.980451
  constraint.normal_force: -0.612288
  constraint.friction+: -0.270549
  constraint.friction-: -0.185453
  constraint.torso: 4.46563e-06
  constraint.clearance: -5.52052e-07
  constraint.corner_current_back: -4.22658
  constraint.corner_target_near: -2.62802
  constraint.clearance_mid: -3.59234
  constraint.swing_descent: -17.4702
  constraint.impact_friction+: -0.415398
  constraint.impact_friction-: -0.581161
  constraint.liftoff: -0.150066
  constraint.speed_min: -0.324158
