format: rcbf-gait-1
model:
  file: models/rabbit.yaml
  load_mass: 10
  load_position: 0.23999999999999999
  rotor_inertia: false
  femur_length: 0.40000000000000002
  tibia_length: 0.40000000000000002
phase:
  theta_plus: -0.41836599413925674
  theta_minus: 0.42687359832652361
bezier:
  degree: 5
  coefficients:
    q31: [-0.96559531197095083, -0.92756997262330698, -0.41946707378982351, -0.077364330183785149, -0.6024567383514573, -0.092688588132926741]
    q32: [-0.092688588132926741, 0.32003460714774473, 0.048376202105139918, -0.9644451007083813, -1.4695801734267755, -0.96559531197095083]
    q41: [0.30248399255785674, 0.54910404617375175, 6.3527471044072525e-22, 1.207021949837378e-20, 0.64121420113775474, 0.2471497298133693]
    q42: [0.2471497298133693, -0.33269559915952368, 1.4885153861310234, 1.7529238573312791, 1.2252883310498914, 0.30248399255785674]
properties:
  dtheta_plus: 1.3894950423055241
  step_length: 0.65000000000000013
  step_duration: 1.0030680841341586
  speed: 0.64801184513918175
  max_abs_torque: 83.546264310931321
  min_normal_force_mg: 0.76764278381531892
  max_friction_ratio: 0.46807048133635198
  swing_clearance_mid: 0.18567610098181495
  cost_of_transport: 0.26469152160974263
  torque_cost: 1201.3434012942776
  zero_dynamics_eigenvalue: 0.56014181015668107
  impact_friction_ratio: 0.49999796192459584
  liftoff_velocity: 0.47353114473011704
provenance:
  command: rcbf gait library --clearance-floor 0.06 --descent-rate 0.1 --speed-min 0.3 --friction 0.5 --torso-max 0.6 --reach-r1 0.5 --step-first 0.3 --step-spacing 0.05 --step-count 8 --max-seconds 60 --height-min -0.2 --height-max 0.2 --height-spacing 0.05 --out gaits/heights_grid --loads 0,5,10,15,20 (load 10 kg) (step 0.65 m, degree 5, started from rabbit_0.60.yaml)
  rcbf_version: 0.1.0
  git: 1323ce1-dirty
  date: 2026-12-22T11:13:51Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 1201.34
  max_constraint_violation: 4.08805e-06
  feasible: true
  evaluations: 3437
  seconds: 0.539422
  nlopt_status: 3
  settings.step_length: 0.65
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
  constraint.periodicity: -4.08805e-06
  constraint.eigenvalue: -0.339858
  constraint.phase_velocity: -5.50085
  constraint.torque_q31: -0.689776
  constraint.torque_q32: -0.810622
  constraint.torque_q41: -0.964968
  constraint.torque_q42: -0.967088
  constraint.normal_force: -0.567641
  constraint.friction+: -0.0245106
  constraint.friction-: -0.197429
  constraint.torso: -0.290895
  constraint.reach: -0.4
  constraint.clearance: -0.0634408
  constraint.clearance_mid: -2.71352
  constraint.swing_descent: -2.3252
  constraint.impact_friction+: -0.894426
  constraint.impact_friction-: -1.82291e-06
  constraint.liftoff: -0.205264
  constraint.speed_min: -1.16008
