format: rcbf-gait-1
model:
  file: models/rabbit.yaml
  load_mass: 15
  load_position: 0.23999999999999999
  rotor_inertia: false
  femur_length: 0.40000000000000002
  tibia_length: 0.40000000000000002
phase:
  theta_plus: -0.19287242941499519
  theta_minus: 0.26250056325817311
bezier:
  degree: 5
  coefficients:
    q31: [-0.22362363659533793, -0.025018840490039163, -0.083293374733576078, 0.17313458465661002, -0.085102336733666739, -0.019076833739834348]
    q32: [-0.019076833739834348, 0.014005565066835542, -0.47509178918734596, -1.0692532178730705, -0.54319460349241877, -0.22362363659533793]
    q41: [0.13926330978932894, -0.011569385119640341, 0, 2.6581380427662376e-15, 0.48060611427290484, 0.64091568942465837]
    q42: [0.64091568942465837, 0.79218436503358691, 1.1168624040341781, 1.8, 0.50606003645966902, 0.13926330978932894]
properties:
  dtheta_plus: 0.77740040884164729
  step_length: 0.34999999999999987
  step_height: -0.050000000000000003
  step_duration: 1.1616016728612342
  speed: 0.30130810602044572
  max_abs_torque: 45.561144504136742
  min_normal_force_mg: 1.0606275416676936
  max_friction_ratio: 0.35896604527573717
  swing_clearance_mid: 0.12491766271884103
  cost_of_transport: 0.30291798672812098
  torque_cost: 1356.1947875385517
  zero_dynamics_eigenvalue: 0.55411951273523485
  impact_friction_ratio: 0.12708866843652877
  liftoff_velocity: 0.44003779624568129
provenance:
  command: rcbf gait library --clearance-floor 0.06 --descent-rate 0.1 --speed-min 0.3 --friction 0.5 --torso-max 0.6 --reach-r1 0.5 --touchdown-forward 0 --contact-pull-mass 200 --step-first 0.3 --step-spacing 0.05 --step-count 8 --max-seconds 60 --height-min -0.2 --height-max 0.2 --height-spacing 0.05 --out gaits/heights_grid_pull --loads 0,5,10,15,20 (load 15 kg) (step 0.35 m, height -0.05 m, degree 5, started from rabbit_0.35.yaml)
  rcbf_version: 0.1.0
  git: 36f80cc-dirty
  date: 2026-12-22T13:42:41Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 1356.19
  max_constraint_violation: 4.39057e-06
  feasible: true
  evaluations: 799
  seconds: 0.136552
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
  constraint.periodicity: -2.25444e-06
  constraint.eigenvalue: -0.34588
  constraint.phase_velocity: -5.85477e-05
  constraint.torque_q31: -0.934983
  constraint.torque_q32: -0.970458
  constraint.torque_q41: -0.908241
  constraint.torque_q42: -0.991547
  constraint.normal_force: -0.861397
  constraint.friction+: -0.185818
  constraint.friction-: -0.46726
  constraint.torso: -0.928685
  constraint.contact_pull: 4.39057e-06
  constraint.reach: -0.4
  constraint.clearance: -4.73758e-10
  constraint.corner_previous_front: 5.75563e-08
  constraint.corner_current_front: -2.09523
  constraint.clearance_mid: -1.49835
  constraint.swing_descent: -5.57385
  constraint.touchdown_forward: 4.18268e-09
  constraint.impact_friction+: -0.622085
  constraint.impact_friction-: -0.369936
  constraint.liftoff: -0.353294
  constraint.speed_min: -0.00437388
