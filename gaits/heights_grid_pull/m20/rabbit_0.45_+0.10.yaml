format: rcbf-gait-1
model:
  file: models/rabbit.yaml
  load_mass: 20
  load_position: 0.23999999999999999
  rotor_inertia: false
  femur_length: 0.40000000000000002
  tibia_length: 0.40000000000000002
phase:
  theta_plus: -0.34864585236798373
  theta_minus: 0.26027935881648318
bezier:
  degree: 5
  coefficients:
    q31: [-1.1259873527595818, -1.6601554759646628, -0.87651995949529238, 0.38730542082383312, 0.19147500079619514, -0.099332901886781899]
    q32: [-0.099332901886781899, -0.62258857929131961, 1.4072066196159654, -0.93266256089059807, -1.4999985, -1.1259873527595818]
    q41: [0.92897373873705713, 1.1150980085743796, 2.5969593825043727e-21, 3.8626749666812164e-21, 2.2556181328555373e-21, 0.093515259360390943]
    q42: [0.093515259360390943, 0.24474883628572297, 1.8, 0.64886424876151105, 1.8, 0.92897373873705713]
properties:
  dtheta_plus: 0.49789798216086961
  step_length: 0.45000000000000001
  step_height: 0.10000000000000001
  step_duration: 1.4999962037290266
  speed: 0.30000075925611625
  max_abs_torque: 120.96503270133385
  min_normal_force_mg: 1.252654483841213
  max_friction_ratio: 0.36107150857104375
  swing_clearance_mid: 0.23887575944323314
  cost_of_transport: 0.67565899668944229
  torque_cost: 9172.9697262970112
  zero_dynamics_eigenvalue: 0.54690450898127907
  impact_friction_ratio: 0.11532632667678035
  liftoff_velocity: 0.10158579432420248
provenance:
  command: rcbf gait library --clearance-floor 0.06 --descent-rate 0.1 --speed-min 0.3 --friction 0.5 --torso-max 0.6 --reach-r1 0.5 --touchdown-forward 0 --contact-pull-mass 200 --step-first 0.3 --step-spacing 0.05 --step-count 8 --max-seconds 60 --height-min -0.2 --height-max 0.2 --height-spacing 0.05 --out gaits/heights_grid_pull --loads 0,5,10,15,20 (load 20 kg) (step 0.45 m, height 0.1 m, degree 5, started from rabbit_0.45_+0.05.yaml)
  rcbf_version: 0.1.0
  git: 36f80cc-dirty
  date: 2026-12-22T13:44:06Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 9172.97
  max_constraint_violation: 3.40882e-06
  feasible: true
  evaluations: 4716
  seconds: 0.759338
  nlopt_status: 3
  settings.step_length: 0.45
  settings.step_height: 0.1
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
  constraint.periodicity: 2.04465e-07
  constraint.eigenvalue: -0.353095
  constraint.phase_velocity: -0.489213
  constraint.torque_q31: -0.795566
  constraint.torque_q32: -0.742168
  constraint.torque_q41: -0.349665
  constraint.torque_q42: -0.964426
  constraint.normal_force: -1.05265
  constraint.friction+: -0.428972
  constraint.friction-: -0.282643
  constraint.torso: -1.4449e-07
  constraint.contact_pull: -1.01982
  constraint.reach: -0.139818
  constraint.clearance: 1.5398e-07
  constraint.corner_current_back: -2.51724
  constraint.corner_target_near: -1.78283
  constraint.clearance_mid: -3.77752
  constraint.swing_descent: -19.3459
  constraint.touchdown_forward: -4.7348
  constraint.impact_friction+: -0.382141
  constraint.impact_friction-: -0.611275
  constraint.liftoff: -0.157516
  constraint.speed_min: 3.40882e-06
