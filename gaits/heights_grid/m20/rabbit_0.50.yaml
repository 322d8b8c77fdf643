format: rcbf-gait-1
model:
  file: models/rabbit.yaml
  load_mass: 20
  load_position: 0.23999999999999999
  rotor_inertia: false
  femur_length: 0.40000000000000002
  tibia_length: 0.40000000000000002
phase:
  theta_plus: -0.30559940829956989
  theta_minus: 0.33300783589758409
bezier:
  degree: 5
  coefficients:
    q31: [-0.61243597344618317, -0.53362666783863211, -0.11737801127044199, 0.12840703258126346, -0.044866749658482016, 0.15005116811702976]
    q32: [0.15005116811702976, 0.11105389313626648, 0.23113364322955066, -0.40174345161384262, -1.1017023396239598, -0.61243597344618317]
    q41: [0.26974065350578574, 0.21828508796541271, 0, 0, 1.6940658945086007e-20, 0.02198085877366791]
    q42: [0.02198085877366791, 0.16416406018355897, 0.9213546461870965, 0.9662467618253453, 1.3677530982940922, 0.26974065350578574]
properties:
  dtheta_plus: 0.88562368155238946
  step_length: 0.49999999999999989
  step_duration: 1.1590817677416712
  speed: 0.4313759511325837
  max_abs_torque: 44.19227296771659
  min_normal_force_mg: 0.67775130338414458
  max_friction_ratio: 0.49997463782953167
  swing_clearance_mid: 0.09953410426265269
  cost_of_transport: 0.19762185261012591
  torque_cost: 646.13269441845625
  zero_dynamics_eigenvalue: 0.58037802833832985
  impact_friction_ratio: 0.3763500774289919
  liftoff_velocity: 0.42715469274393109
provenance:
  command: rcbf gait library --clearance-floor 0.06 --descent-rate 0.1 --speed-min 0.3 --friction 0.5 --torso-max 0.6 --reach-r1 0.5 --step-first 0.3 --step-spacing 0.05 --step-count 8 --max-seconds 60 --height-min -0.2 --height-max 0.2 --height-spacing 0.05 --out gaits/heights_grid --loads 0,5,10,15,20 (load 20 kg) (step 0.5 m, degree 5, started from rabbit_0.45.yaml)
  rcbf_version: 0.1.0
  git: 1323ce1-dirty
  date: 2026-12-22T11:15:11Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 646.129
  max_constraint_violation: 3.93612e-06
  feasible: true
  evaluations: 3556
  seconds: 0.546063
  nlopt_status: 3
  settings.step_length: 0.5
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
  constraint.periodicity: -3.93612e-06
  constraint.eigenvalue: -0.319622
  constraint.phase_velocity: -1.39184
  constraint.torque_q31: -0.945071
  constraint.torque_q32: -0.913201
  constraint.torque_q41: -0.989048
  constraint.torque_q42: -0.945394
  constraint.normal_force: -0.477747
  constraint.friction+: -1.5997e-05
  constraint.friction-: -0.455259
  constraint.torso: -0.688027
  constraint.reach: -0.4
  constraint.clearance: -0.0808715
  constraint.clearance_mid: -0.990682
  constraint.swing_descent: -3.45605
  constraint.impact_friction+: -0.820188
  constraint.impact_friction-: -0.115726
  constraint.liftoff: -0.276618
  constraint.speed_min: -0.437955
