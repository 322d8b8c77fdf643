format: rcbf-gait-1
model:
  file: models/rabbit.yaml
  load_mass: 10
  load_position: 0.23999999999999999
  rotor_inertia: false
  femur_length: 0.40000000000000002
  tibia_length: 0.40000000000000002
phase:
  theta_plus: -0.59711719545841946
  theta_minus: 0.35759644960592407
bezier:
  degree: 5
  coefficients:
    q31: [-1.4638708718862317, -2.1995900561436086, -0.85047736358170312, 0.41010195136408789, -0.1841175848223984, -0.0041313640542672836]
    q32: [-0.0041313640542672836, 0.093513018662046879, 0.85417052743166499, -1.49999983617365, -1.5, -1.4638708718862317]
    q41: [1.2000012, 1.4613080887847696, 0, 1.1884352489743897, 1.8, 0.18994947446475813]
    q42: [0.18994947446475813, -1.2918620877273521, 1.7999992985233808, 1.8, 1.6243492272401012, 1.2000012]
properties:
  dtheta_plus: 0.5745300434201559
  step_length: 0.65000000000000013
  step_height: 0.20000000000000001
  step_duration: 816280.61807362863
  speed: 7.9629478589600674e-07
  max_abs_torque: 114.49193897485547
  min_normal_force_mg: 0.73126954355675133
  max_friction_ratio: 0.63548262509413278
  swing_clearance_mid: 0.059760841179461011
  cost_of_transport: 1.2905573283910188
  torque_cost: 12706926619.106712
  zero_dynamics_eigenvalue: 0.52103696329557914
  impact_friction_ratio: 0.12221811682355994
  liftoff_velocity: 0.03612618346712218
provenance:
  command: rcbf gait library --clearance-floor 0.06 --descent-rate 0.1 --speed-min 0.3 --friction 0.5 --torso-max 0.6 --reach-r1 0.5 --step-first 0.3 --step-spacing 0.05 --step-count 8 --max-seconds 60 --height-min -0.2 --height-max 0.2 --height-spacing 0.05 --out gaits/heights_grid --loads 0,5,10,15,20 (load 10 kg) (step 0.65 m, height 0.2 m, degree 5, started from rabbit_0.65_+0.10.yaml)
  rcbf_version: 0.1.0
  git: 1323ce1-dirty
  date: 2026-12-22T11:14:09Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 24925
  max_constraint_violation: 0.306408
  feasible: false
  evaluations: 4927
  seconds: 0.881268
  nlopt_status: 3
  settings.step_length: 0.65
  settings.step_height: 0.2
  settings.stone_width: 0.05
  settings.corner_clearance: 0.02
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
  constraint.periodicity: -0.306408
  constraint.eigenvalue: -0.378963
  constraint.phase_velocity: -1.63561
  constraint.torque_q31: 0.146457
  constraint.torque_q32: -0.575854
  constraint.torque_q41: -0.160238
  constraint.torque_q42: -0.939693
  constraint.normal_force: -0.0742207
  constraint.friction+: 0.0623311
  constraint.friction-: 0.0779018
  constraint.torso: 4.89861e-05
  constraint.reach: -0.0413138
  constraint.clearance: 0.0786566
  constraint.corner_current_back: -1.20272
  constraint.corner_target_near: -2.15954
  constraint.clearance_mid: -0.195217
  constraint.swing_descent: -15.3843
  constraint.impact_friction+: -0.374992
  constraint.impact_friction-: -0.617622
  constraint.liftoff: -0.0677376
  constraint.speed_min: -0.499587
