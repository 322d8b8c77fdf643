format: rcbf-gait-1
model:
  file: models/rabbit.yaml
  load_mass: 20
  load_position: 0.23999999999999999
  rotor_inertia: false
  femur_length: 0.40000000000000002
  tibia_length: 0.40000000000000002
phase:
  theta_plus: -0.18955581735277488
  theta_minus: 0.26559685277220335
bezier:
  degree: 5
  coefficients:
    q31: [-0.21619664200191643, -0.011200485915908887, -0.08300239258145263, 0.13710119674587862, -0.078288502582406147, -0.008027280738755381]
    q32: [-0.008027280738755381, 0.022168170883026927, -0.70119002605232361, -0.78616888060616708, -0.55761107770881302, -0.21619664200191643]
    q41: [0.13724328994208226, -0.020974097013162746, 1.691418916548431e-20, 5.9879935414958695e-19, 0.4684077900123903, 0.63120990766571661]
    q42: [0.63120990766571661, 0.7934777485541249, 1.5633268126036322, 0.79630137571621273, 0.53663256797083037, 0.13724328994208226]
properties:
  dtheta_plus: 0.77105851077300624
  step_length: 0.34999999999999987
  step_height: -0.050000000000000003
  step_duration: 1.1614399382419374
  speed: 0.30135006423990562
  max_abs_torque: 47.54196868379077
  min_normal_force_mg: 1.1226698677659719
  max_friction_ratio: 0.32732438426240851
  swing_clearance_mid: 0.092684574145252996
  cost_of_transport: 0.28976662283000448
  torque_cost: 1515.8517274570972
  zero_dynamics_eigenvalue: 0.54997426993545551
  impact_friction_ratio: 0.12550295268454159
  liftoff_velocity: 0.44601850572302465
provenance:
  command: rcbf gait library --clearance-floor 0.06 --descent-rate 0.1 --speed-min 0.3 --friction 0.5 --torso-max 0.6 --reach-r1 0.5 --touchdown-forward 0 --contact-pull-mass 200 --step-first 0.3 --step-spacing 0.05 --step-count 8 --max-seconds 60 --height-min -0.2 --height-max 0.2 --height-spacing 0.05 --out gaits/heights_grid_pull --loads 0,5,10,15,20 (load 20 kg) (step 0.35 m, height -0.05 m, degree 5, started from rabbit_0.35.yaml)
  rcbf_version: 0.1.0
  git: 36f80cc-dirty
  date: 2026-12-22T13:44:00Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 1515.85
  max_constraint_violation: 4.89157e-06
  feasible: true
  evaluations: 3519
  seconds: 0.563564
  nlopt_status: 3
  settings.step_length: 0.35
  settings.step_height: -0.05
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
  constraint.periodicity: -2.31899e-06
  constraint.eigenvalue: -0.350026
  constraint.phase_velocity: -5.56058e-05
  constraint.torque_q31: -0.963815
  constraint.torque_q32: -0.950311
  constraint.torque_q41: -0.900561
  constraint.torque_q42: -0.993982
  constraint.normal_force: -0.928036
  constraint.friction+: -0.238837
  constraint.friction-: -0.54578
  constraint.torso: -0.922925
  constraint.contact_pull: 4.89157e-06
  constraint.reach: -0.379796
  constraint.clearance: 3.89387e-11
  constraint.corner_previous_front: -0.040881
  constraint.corner_current_front: -1.5666
  constraint.clearance_mid: -0.853691
  constraint.swing_descent: -5.66014
  constraint.touchdown_forward: 8.20399e-11
  constraint.impact_friction+: -0.620634
  constraint.impact_friction-: -0.371582
  constraint.liftoff: -0.354334
  constraint.speed_min: -0.00451335
