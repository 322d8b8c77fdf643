format: rcbf-gait-1
model:
  file: models/rabbit.yaml
  load_mass: 10
  load_position: 0.23999999999999999
  rotor_inertia: false
  femur_length: 0.40000000000000002
  tibia_length: 0.40000000000000002
phase:
  theta_plus: -0.17285691346570398
  theta_minus: 0.20671293642221278
bezier:
  degree: 5
  coefficients:
    q31: [-0.31795653330962581, -0.079206737186514525, -0.0045036585550304545, 0.038153498543773055, 0.074222602361236692, 0.12185258741711029]
    q32: [0.12185258741711029, 0.10348394578658748, -0.36437219033888307, -0.81842940161351163, -0.70219962415687609, -0.31795653330962581]
    q41: [0.27528869758317787, -0.0036858984776035331, 3.304517632236636e-17, 0, 1.9026043691420979e-16, 0.15481015590553918]
    q42: [0.15481015590553918, 0.36424100971548701, 1.8, 1.8, 1.1936340815509432, 0.27528869758317787]
properties:
  dtheta_plus: 0.80522580317810699
  step_length: 0.30000000000000004
  step_duration: 0.75498601551711464
  speed: 0.39735835344515652
  max_abs_torque: 17.832736430286602
  min_normal_force_mg: 0.75432196513878758
  max_friction_ratio: 0.31093194342550595
  swing_clearance_mid: 0.19937249626360803
  cost_of_transport: 0.17448059325750478
  torque_cost: 119.52974602241883
  zero_dynamics_eigenvalue: 0.70497624740760922
  impact_friction_ratio: 0.29265644517945366
  liftoff_velocity: 0.44637728885454919
provenance:
  command: rcbf gait library --clearance-floor 0.06 --descent-rate 0.1 --speed-min 0.3 --friction 0.5 --torso-max 0.6 --reach-r1 0.5 --step-first 0.3 --step-spacing 0.05 --step-count 8 --max-seconds 60 --height-min -0.2 --height-max 0.2 --height-spacing 0.05 --out gaits/heights_grid --loads 0,5,10,15,20 (load 10 kg) (step 0.3 m, degree 5, started from rabbit_0.35.yaml)
  rcbf_version: 0.1.0
  git: 1323ce1-dirty
  date: 2026-12-22T11:13:48Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 119.53
  max_constraint_violation: 3.85298e-07
  feasible: true
  evaluations: 531
  seconds: 0.0832522
  nlopt_status: 3
  settings.step_length: 0.3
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
  constraint.periodicity: 3.17956e-07
  constraint.eigenvalue: -0.195024
  constraint.phase_velocity: -2.11513
  constraint.torque_q31: -0.994311
  constraint.torque_q32: -0.997501
  constraint.torque_q41: -0.99813
  constraint.torque_q42: -0.985866
  constraint.normal_force: -0.554322
  constraint.friction+: -0.16871
  constraint.friction-: -0.327717
  constraint.torso: -0.95317
  constraint.reach: -0.4
  constraint.clearance: 3.85298e-07
  constraint.clearance_mid: -2.98745
  constraint.swing_descent: -5.56765
  constraint.impact_friction+: -0.760747
  constraint.impact_friction-: -0.198997
  constraint.liftoff: -0.422276
  constraint.speed_min: -0.324526
