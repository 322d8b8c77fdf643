format: rcbf-gait-1
model:
  file: models/rabbit.yaml
  load_mass: 5
  load_position: 0.23999999999999999
  rotor_inertia: false
  femur_length: 0.40000000000000002
  tibia_length: 0.40000000000000002
phase:
  theta_plus: -0.30615612613798904
  theta_minus: 0.33235079354153685
bezier:
  degree: 5
  coefficients:
    q31: [-0.67463557193151691, -0.65991388508215876, -0.33722614842189613, 0.19343284088691753, -0.056776701779442169, 0.081829537107909217]
    q32: [0.081829537107909217, 0.051719033539068149, -0.26727977366588379, -0.14500566601676082, -0.96685947029430541, -0.67463557193151691]
    q41: [0.26434799043477136, 0.3296372296593878, 2.541098841762901e-21, 1.7364175418713157e-20, 7.6232965252887031e-21, 0.028431611714970863]
    q42: [0.028431611714970863, 0.14665582134213384, 1.4546338412931947, 0.67348676485030834, 1.0339095428852747, 0.26434799043477136]
properties:
  dtheta_plus: 0.94550423741441558
  step_length: 0.5
  step_duration: 1.0149438701979203
  speed: 0.49263808047089042
  max_abs_torque: 37.131774343005986
  min_normal_force_mg: 0.5466039348418148
  max_friction_ratio: 0.4999999550581305
  swing_clearance_mid: 0.10405147572071022
  cost_of_transport: 0.11632694472513141
  torque_cost: 386.80350376898019
  zero_dynamics_eigenvalue: 0.59296022359836187
  impact_friction_ratio: 0.43592253176204987
  liftoff_velocity: 0.41767197357905284
provenance:
  command: rcbf gait library --clearance-floor 0.06 --descent-rate 0.1 --speed-min 0.3 --friction 0.5 --torso-max 0.6 --reach-r1 0.5 --step-first 0.3 --step-spacing 0.05 --step-count 8 --max-seconds 60 --height-min -0.2 --height-max 0.2 --height-spacing 0.05 --out gaits/heights_grid --loads 0,5,10,15,20 (load 5 kg) (step 0.5 m, degree 5, started from rabbit_0.45.yaml)
  rcbf_version: 0.1.0
  git: 1323ce1-dirty
  date: 2026-12-22T11:14:11Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 386.802
  max_constraint_violation: 1.78325e-06
  feasible: true
  evaluations: 2754
  seconds: 0.426124
  nlopt_status: 3
  settings.step_length: 0.5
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
  constraint.periodicity: -1.78325e-06
  constraint.eigenvalue: -0.30704
  constraint.phase_velocity: -3.35437
  constraint.torque_q31: -0.969284
  constraint.torque_q32: -0.938721
  constraint.torque_q41: -0.992476
  constraint.torque_q42: -0.986052
  constraint.normal_force: -0.346603
  constraint.friction+: 3.19426e-07
  constraint.friction-: -0.304114
  constraint.torso: -0.55702
  constraint.reach: -0.4
  constraint.clearance: -9.84568e-05
  constraint.clearance_mid: -1.08103
  constraint.swing_descent: -2.44838
  constraint.impact_friction+: -0.857949
  constraint.impact_friction-: -0.058739
  constraint.liftoff: -0.288328
  constraint.speed_min: -0.642142
