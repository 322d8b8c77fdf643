format: rcbf-gait-1
model:
  file: models/rabbit.yaml
  load_mass: 15
  load_position: 0.23999999999999999
  rotor_inertia: false
  femur_length: 0.40000000000000002
  tibia_length: 0.40000000000000002
phase:
  theta_plus: -0.28077708660003003
  theta_minus: 0.29028435637705946
bezier:
  degree: 5
  coefficients:
    q31: [-0.46969498002194682, -0.41038782212218539, -0.18919629561702414, 0.18699942483988305, 0.0035975110916788358, 0.16337621093754989]
    q32: [0.16337621093754989, 0.20294327337416779, -0.13910507671557198, -0.76445658980622677, -0.7418406995175445, -0.46969498002194682]
    q41: [0.15193509456704535, 0.23318911945448084, 1.7510182722996117e-17, 2.3038237374132901e-18, 0, 0.027915598602230866]
    q42: [0.027915598602230866, 0.12264863137314279, 1.2583698888313464, 1.045227260941098, 0.34463988038473131, 0.15193509456704535]
properties:
  dtheta_plus: 0.91148447440178981
  step_length: 0.45000000000000001
  step_duration: 1.1850767215157922
  speed: 0.37972225074543692
  max_abs_torque: 42.264832378380419
  min_normal_force_mg: 0.85568490343938686
  max_friction_ratio: 0.49058708061561807
  swing_clearance_mid: 0.065129670387843175
  cost_of_transport: 0.12687471134951167
  torque_cost: 569.40704005574139
  zero_dynamics_eigenvalue: 0.66544529103252681
  impact_friction_ratio: 0.20482780326397548
  liftoff_velocity: 0.37154247070868263
provenance:
  command: rcbf gait library --clearance-floor 0.06 --descent-rate 0.1 --speed-min 0.3 --friction 0.5 --torso-max 0.6 --reach-r1 0.5 --touchdown-forward 0 --contact-pull-mass 200 --step-first 0.3 --step-spacing 0.05 --step-count 8 --max-seconds 60 --height-min -0.2 --height-max 0.2 --height-spacing 0.05 --out gaits/heights_grid_pull --loads 0,5,10,15,20 (load 15 kg) (step 0.45 m, degree 5, built-in initial guess)
  rcbf_version: 0.1.0
  git: 36f80cc-dirty
  date: 2026-12-22T13:42:27Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 569.406
  max_constraint_violation: 3.8391e-06
  feasible: true
  evaluations: 5321
  seconds: 1.27052
  nlopt_status: 3
  settings.step_length: 0.45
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
  constraint.periodicity: -1.48235e-06
  constraint.eigenvalue: -0.234555
  constraint.phase_velocity: -0.718288
  constraint.torque_q31: -0.920608
  constraint.torque_q32: -0.978438
  constraint.torque_q41: -0.978868
  constraint.torque_q42: -0.991867
  constraint.normal_force: -0.655684
  constraint.friction+: -0.00805362
  constraint.friction-: -0.364769
  constraint.torso: -0.800491
  constraint.contact_pull: 3.8391e-06
  constraint.reach: -0.4
  constraint.clearance: -3.51829e-10
  constraint.clearance_mid: -0.302593
  constraint.swing_descent: -4.04504
  constraint.touchdown_forward: -7.58038e-11
  constraint.impact_friction+: -0.690492
  constraint.impact_friction-: -0.289169
  constraint.liftoff: -0.282619
  constraint.speed_min: -0.265759
