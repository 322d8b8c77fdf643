format: rcbf-gait-1
model:
  file: models/rabbit.yaml
  load_mass: 5
  load_position: 0.23999999999999999
  rotor_inertia: false
  femur_length: 0.40000000000000002
  tibia_length: 0.40000000000000002
phase:
  theta_plus: -0.27093363242845658
  theta_minus: 0.57623280018449829
bezier:
  degree: 5
  coefficients:
    q31: [0.12838757052983901, 0.11930795910019168, 0.10808468720003074, 0.58325859799718416, 0.95886236982535822, 0.97623280018449721]
    q32: [0.97623280018449721, 0.81219921357554814, -0.39056171223136055, -1.0154101556247523, 0.13367706596479823, 0.12838757052983901]
    q41: [0.0013575940834066632, -0.074474761288140026, 6.7060335837356956e-16, 1.2434731327009439e-15, 1.4309533595148581e-14, 0]
    q42: [0, 0.138959139304868, 1.8, 1.7999999999999998, 0, 0.0013575940834066632]
properties:
  dtheta_plus: 1.0093738061381938
  step_length: 0.64999999999999991
  step_height: -0.10000000000000001
  step_duration: 1.2472658775854766
  speed: 0.52113988819954282
  max_abs_torque: 73.059991823028213
  min_normal_force_mg: 0.86282918970524014
  max_friction_ratio: 0.41113007097017795
  swing_clearance_mid: 0.11966897682292787
  cost_of_transport: 0.25658069770731429
  torque_cost: 1788.2934705955213
  zero_dynamics_eigenvalue: 0.55216809679172185
  impact_friction_ratio: 0.25673606244770181
  liftoff_velocity: 0.53271285718283445
provenance:
  command: rcbf gait library --clearance-floor 0.06 --descent-rate 0.1 --speed-min 0.3 --friction 0.5 --torso-max 0.6 --reach-r1 0.5 --touchdown-forward 0 --contact-pull-mass 200 --step-first 0.3 --step-spacing 0.05 --step-count 8 --max-seconds 60 --height-min -0.2 --height-max 0.2 --height-spacing 0.05 --out gaits/heights_grid_pull --loads 0,5,10,15,20 (load 5 kg) (step 0.65 m, height -0.1 m, degree 5, started from rabbit_0.65_-0.05.yaml)
  rcbf_version: 0.1.0
  git: 36f80cc-dirty
  date: 2026-12-22T13:42:22Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 1788.29
  max_constraint_violation: 4.12409e-07
  feasible: true
  evaluations: 579
  seconds: 0.140283
  nlopt_status: 3
  settings.step_length: 0.65
  settings.step_height: -0.1
  settings.stone_width: 0.05
  settings.corner_clearance: 0.02
  settings.speed: free
  settings.reach_R1: 0.5
  settings.speed_min: 0.3
  settings.contact_pull_mass: 200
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
  constraint.periodicity: 1.90631e-07
  constraint.eigenvalue: -0.347832
  constraint.phase_velocity: -1.38913
  constraint.torque_q31: -0.762766
  constraint.torque_q32: -0.957086
  constraint.torque_q41: -0.932381
  constraint.torque_q42: -0.991544
  constraint.normal_force: -0.662829
  constraint.friction+: -0.0978853
  constraint.friction-: -0.34294
  constraint.torso: -0.259346
  constraint.contact_pull: 4.12409e-07
  constraint.reach: -0.4
  constraint.clearance: -0.067402
  constraint.corner_previous_front: 4.48511e-08
  constraint.corner_current_front: -2.09298
  constraint.clearance_mid: -1.39338
  constraint.swing_descent: -5.22221
  constraint.touchdown_forward: -1.05741e-09
  constraint.impact_friction+: -0.732965
  constraint.impact_friction-: -0.235623
  constraint.liftoff: -0.332766
  constraint.speed_min: -0.73713
