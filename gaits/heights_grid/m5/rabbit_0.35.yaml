format: rcbf-gait-1
model:
  file: models/rabbit.yaml
  load_mass: 5
  load_position: 0.23999999999999999
  rotor_inertia: false
  femur_length: 0.40000000000000002
  tibia_length: 0.40000000000000002
phase:
  theta_plus: -0.20203273417311493
  theta_minus: 0.24145022732351851
bezier:
  degree: 5
  coefficients:
    q31: [-0.37567200954603724, -0.15598924197899638, -0.059376621490723064, 0.079649636309880117, 0.076485550409322575, 0.16152858783246979]
    q32: [0.16152858783246979, 0.17542558426360719, -0.17705077214869719, -0.75538157653284788, -0.74023082020781661, -0.37567200954603724]
    q41: [0.28268576602679069, 0.047757672824061598, 5.8403467849964091e-17, 1.8005818030356653e-20, 1.5460135164915612e-19, 0.095250494263043523]
    q42: [0.095250494263043523, 0.24164873941604065, 1.3557285858788164, 1.8, 1.1815828700425102, 0.28268576602679069]
properties:
  dtheta_plus: 0.89017156085477034
  step_length: 0.34999999999999998
  step_duration: 0.80122727356809087
  speed: 0.43682986281951103
  max_abs_torque: 14.617597927196954
  min_normal_force_mg: 0.77660383660944288
  max_friction_ratio: 0.33419390773037472
  swing_clearance_mid: 0.16402115464797029
  cost_of_transport: 0.14371714976561503
  torque_cost: 123.87470111722367
  zero_dynamics_eigenvalue: 0.68936717534573866
  impact_friction_ratio: 0.35368903027879861
  liftoff_velocity: 0.4398842270213153
provenance:
  command: rcbf gait library --clearance-floor 0.06 --descent-rate 0.1 --speed-min 0.3 --friction 0.5 --torso-max 0.6 --step-first 0.3 --step-spacing 0.05 --step-count 8 --max-seconds 60 --height-min -0.2 --height-max 0.2 --height-spacing 0.05 --out gaits/heights_grid/m5 (step 0.35 m, degree 5, started from rabbit_0.40.yaml)
  rcbf_version: 0.1.0
  git: 5f7d850-dirty
  date: 2026-12-22T10:32:10Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 123.874
  max_constraint_violation: 3.86093e-06
  feasible: true
  evaluations: 582
  seconds: 0.128223
  nlopt_status: 3
  settings.step_length: 0.35
  settings.speed: free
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
  constraint.periodicity: -3.86093e-06
  constraint.eigenvalue: -0.210633
  constraint.phase_velocity: -2.68052
  constraint.torque_q31: -0.990933
  constraint.torque_q32: -0.995088
  constraint.torque_q41: -0.997389
  constraint.torque_q42: -0.990503
  constraint.normal_force: -0.5766
  constraint.friction+: -0.141015
  constraint.friction-: -0.292714
  constraint.torso: -0.927602
  constraint.clearance: -3.82994e-07
  constraint.clearance_mid: -2.28042
  constraint.swing_descent: -4.39488
  constraint.impact_friction+: -0.804831
  constraint.impact_friction-: -0.137937
  constraint.liftoff: -0.37805
  constraint.speed_min: -0.456123
