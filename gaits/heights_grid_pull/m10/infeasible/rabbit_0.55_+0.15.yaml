format: rcbf-gait-1
model:
  file: models/rabbit.yaml
  load_mass: 10
  load_position: 0.23999999999999999
  rotor_inertia: false
  femur_length: 0.40000000000000002
  tibia_length: 0.40000000000000002
phase:
  theta_plus: -0.48735762339875155
  theta_minus: 0.28307918662995024
bezier:
  degree: 5
  coefficients:
    q31: [-1.334603222083496, -2.2030330639524807, -0.14554934934273431, -0.37074093698651661, 0.33239724589947156, -0.11239984139674952]
    q32: [-0.11239984139674952, -0.88161954106742335, 1.4062753254720073, -0.90858757255609168, -1.4999999997688496, -1.334603222083496]
    q41: [1.0203274859294322, 1.3963988310327662, 0, 0, 0, 0.1167943446133427]
    q42: [0.1167943446133427, 0.3121163284440801, 1.8, 1.8, 1.8, 1.0203274859294322]
properties:
  dtheta_plus: 0.19312909823119023
  step_length: 0.54999999999999993
  step_height: 0.14999999999999999
  step_duration: 743471.72970022215
  speed: 7.3977258048771718e-07
  max_abs_torque: 58.867594302960953
  min_normal_force_mg: 0.93568043612690555
  max_friction_ratio: 0.30557940912890208
  swing_clearance_mid: 0.36058664798248247
  cost_of_transport: 0.52024253017793642
  torque_cost: 1993156539.5462906
  zero_dynamics_eigenvalue: 0.42334998774949084
  impact_friction_ratio: 0.0050892787708654045
  liftoff_velocity: 0.032828997777923467
provenance:
  command: rcbf gait library --clearance-floor 0.06 --descent-rate 0.1 --speed-min 0.3 --friction 0.5 --torso-max 0.6 --reach-r1 0.5 --touchdown-forward 0 --contact-pull-mass 200 --step-first 0.3 --step-spacing 0.05 --step-count 8 --max-seconds 60 --height-min -0.2 --height-max 0.2 --height-spacing 0.05 --out gaits/heights_grid_pull --loads 0,5,10,15,20 (load 10 kg) (step 0.55 m, height 0.15 m, degree 5, started from rabbit_0.55_+0.10.yaml)
  rcbf_version: 0.1.0
  git: 36f80cc-dirty
  date: 2026-12-22T13:41:20Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 3.19123e+08
  max_constraint_violation: 7.35898
  feasible: false
  evaluations: 1437
  seconds: 0.38263
  nlopt_status: 3
  settings.step_length: 0.55
  settings.step_height: 0.15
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
  constraint.periodicity: -0.528769
  constraint.eigenvalue: -0.47665
  constraint.phase_velocity: 7.35898
  constraint.torque_q31: -0.624462
  constraint.torque_q32: -0.838368
  constraint.torque_q41: -0.44535
  constraint.torque_q42: -0.974098
  constraint.normal_force: -0.655725
  constraint.friction+: -0.400891
  constraint.friction-: -0.11285
  constraint.torso: 0.0199396
  constraint.contact_pull: 0.0112848
  constraint.reach: -0.4
  constraint.clearance: 0.0987488
  constraint.corner_current_back: -4.65443
  constraint.corner_target_near: -0.691407
  constraint.clearance_mid: -6.21173
  constraint.swing_descent: -16.839
  constraint.touchdown_forward: -0.404748
  constraint.impact_friction+: -0.505083
  constraint.impact_friction-: -0.494904
  constraint.liftoff: -0.122999
  constraint.speed_min: 0.999993
