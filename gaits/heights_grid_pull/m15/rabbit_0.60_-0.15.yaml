format: rcbf-gait-1
model:
  file: models/rabbit.yaml
  load_mass: 15
  load_position: 0.23999999999999999
  rotor_inertia: false
  femur_length: 0.40000000000000002
  tibia_length: 0.40000000000000002
phase:
  theta_plus: -0.27524617192851264
  theta_minus: 0.55294639604254903
bezier:
  degree: 5
  coefficients:
    q31: [-0.12159101900740524, -0.26234158343799696, -0.0068018342081345015, 0.59519108518453534, 0.27059785160172478, 0.28143012874218709]
    q32: [0.28143012874218709, 0.0069257980693324672, -0.37149168309440206, -0.61760143388004851, -0.15166552198617039, -0.12159101900740524]
    q41: [0.0020402222886639334, -0.091954044846471808, 4.1292856178647142e-21, 0.22402223163791851, 0.71670265106157571, 0.85238306273160258]
    q42: [0.85238306273160258, 0.93117728695655333, 1.359367617203773, 1.7598628643081704, 1.8899422635611576e-20, 0.0020402222886639334]
properties:
  dtheta_plus: 0.71771624208794993
  step_length: 0.59999999999999987
  step_height: -0.14999999999999999
  step_duration: 1.553021452797708
  speed: 0.38634366506600609
  max_abs_torque: 79.765008022107992
  min_normal_force_mg: 1.0906789008754363
  max_friction_ratio: 0.49999957284243568
  swing_clearance_mid: 0.11979264413162388
  cost_of_transport: 0.29888003251118628
  torque_cost: 3198.4445659406329
  zero_dynamics_eigenvalue: 0.44781378682787321
  impact_friction_ratio: 0.26521132752288207
  liftoff_velocity: 0.40032618052723767
provenance:
  command: rcbf gait library --clearance-floor 0.06 --descent-rate 0.1 --speed-min 0.3 --friction 0.5 --torso-max 0.6 --reach-r1 0.5 --touchdown-forward 0 --contact-pull-mass 200 --step-first 0.3 --step-spacing 0.05 --step-count 8 --max-seconds 60 --height-min -0.2 --height-max 0.2 --height-spacing 0.05 --out gaits/heights_grid_pull --loads 0,5,10,15,20 (load 15 kg) (step 0.6 m, height -0.15 m, degree 5, started from rabbit_0.60_-0.10.yaml)
  rcbf_version: 0.1.0
  git: 36f80cc-dirty
  date: 2026-12-22T13:43:04Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 3198.45
  max_constraint_violation: 6.14113e-06
  feasible: true
  evaluations: 1326
  seconds: 0.347371
  nlopt_status: 3
  settings.step_length: 0.6
  settings.step_height: -0.15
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
  constraint.periodicity: 1.34617e-06
  constraint.eigenvalue: -0.452186
  constraint.phase_velocity: -0.12682
  constraint.torque_q31: -0.850252
  constraint.torque_q32: -0.987103
  constraint.torque_q41: -0.719034
  constraint.torque_q42: -0.975216
  constraint.normal_force: -0.890683
  constraint.friction+: -5.83338e-07
  constraint.friction-: -0.43058
  constraint.torso: -0.580599
  constraint.contact_pull: 4.23599e-06
  constraint.reach: -0.4
  constraint.clearance: 3.47877e-07
  constraint.corner_previous_front: 6.14113e-06
  constraint.corner_current_front: -2.08776
  constraint.clearance_mid: -1.39585
  constraint.swing_descent: -5.52811
  constraint.touchdown_forward: -1.77673e-07
  constraint.impact_friction+: -0.739641
  constraint.impact_friction-: -0.226943
  constraint.liftoff: -0.223633
  constraint.speed_min: -0.287788
