format: rcbf-gait-1
model:
  file: models/rabbit.yaml
  load_mass: 0
  rotor_inertia: false
  femur_length: 0.40000000000000002
  tibia_length: 0.40000000000000002
phase:
  theta_plus: -0.23462117315720821
  theta_minus: 0.15608464051821228
bezier:
  degree: 5
  coefficients:
    q31: [-0.72060059750827654, -0.66168360506958956, -0.37992350663870655, 0.35428765170578463, -0.017509212630598552, -0.094709294586554763]
    q32: [-0.094709294586554763, -0.32285866240379218, -0.55943089986989647, -1.4693353268098825, -1.3585278486869587, -0.72060059750827654]
    q41: [0.65293411926725331, 0.38699554856780755, 0, 0, 1.5253706803845362e-19, 0.18256314077465072]
    q42: [0.18256314077465072, 0.43851058537904553, 1.2780772491589831, 1.8, 1.8, 0.65293411926725331]
properties:
  dtheta_plus: 0.53568565914254351
  step_length: 0.29999999999999999
  step_height: 0.050000000000000003
  step_duration: 0.99996671437925833
  speed: 0.30000998601861334
  max_abs_torque: 34.623698459756795
  min_normal_force_mg: 0.64213727703812884
  max_friction_ratio: 0.22331390022228717
  swing_clearance_mid: 0.18307090736702675
  cost_of_transport: 0.42728209723914606
  torque_cost: 1438.6074796945004
  zero_dynamics_eigenvalue: 0.56423161133255684
  impact_friction_ratio: 0.041638898282042487
  liftoff_velocity: 0.42918547375772054
provenance:
  command: rcbf gait library --clearance-floor 0.06 --descent-rate 0.1 --speed-min 0.3 --friction 0.5 --torso-max 0.6 --reach-r1 0.5 --touchdown-forward 0 --contact-pull-mass 200 --step-first 0.3 --step-spacing 0.05 --step-count 8 --max-seconds 60 --height-min -0.2 --height-max 0.2 --height-spacing 0.05 --out gaits/heights_grid_pull --loads 0,5,10,15,20 (load 0 kg) (step 0.3 m, height 0.05 m, degree 5, started from rabbit_0.30.yaml)
  rcbf_version: 0.1.0
  git: 36f80cc-dirty
  date: 2026-12-22T13:43:17Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 1438.57
  max_constraint_violation: 5.47806e-06
  feasible: true
  evaluations: 4597
  seconds: 1.13049
  nlopt_status: 3
  settings.step_length: 0.3
  settings.step_height: 0.05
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
  constraint.periodicity: 5.47806e-06
  constraint.eigenvalue: -0.335768
  constraint.phase_velocity: -1.57808
  constraint.torque_q31: -0.946811
  constraint.torque_q32: -0.974042
  constraint.torque_q41: -0.973852
  constraint.torque_q42: -0.979007
  constraint.normal_force: -0.442139
  constraint.friction+: -0.177672
  constraint.friction-: -0.357348
  constraint.torso: -0.62224
  constraint.contact_pull: 4.78135e-06
  constraint.reach: 8.85485e-07
  constraint.clearance: 4.46077e-07
  constraint.corner_current_back: -2.06774
  constraint.corner_target_near: -3.67586
  constraint.clearance_mid: -2.66142
  constraint.swing_descent: -22.2905
  constraint.touchdown_forward: -3.77197e-06
  constraint.impact_friction+: -0.457964
  constraint.impact_friction-: -0.54117
  constraint.liftoff: -0.579005
  constraint.speed_min: 4.70503e-07
