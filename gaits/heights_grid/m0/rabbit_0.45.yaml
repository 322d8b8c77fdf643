format: rcbf-gait-1
model:
  file: models/rabbit.yaml
  load_mass: 0
  rotor_inertia: false
  femur_length: 0.40000000000000002
  tibia_length: 0.40000000000000002
phase:
  theta_plus: -0.26443733853537005
  theta_minus: 0.30975371981260835
bezier:
  degree: 5
  coefficients:
    q31: [-0.6109113489971606, -0.47545902186378913, -0.14975812264226424, 0.059749442482098451, -0.011641667653303715, 0.1011239168713918]
    q32: [0.1011239168713918, 0.091456206653162495, -0.017732833103076162, -0.53440503022529551, -0.96908601278541184, -0.6109113489971606]
    q41: [0.33109509112175883, 0.2161309235288767, 2.8053731213062427e-18, 1.1011428314305904e-20, 3.0154372922253092e-17, 0.055406676080610812]
    q42: [0.055406676080610812, 0.18807608472901924, 1.2072515658753697, 1.0714542602655446, 1.2926811496736967, 0.33109509112175883]
properties:
  dtheta_plus: 0.97238834867771051
  step_length: 0.44999999999999996
  step_duration: 0.89420032435966224
  speed: 0.50324293979902701
  max_abs_torque: 28.799035158261653
  min_normal_force_mg: 0.59079348599782588
  max_friction_ratio: 0.4341044586433162
  swing_clearance_mid: 0.11529828176149209
  cost_of_transport: 0.14706982180720835
  torque_cost: 245.38914781431396
  zero_dynamics_eigenvalue: 0.58631747301116854
  impact_friction_ratio: 0.42047749003127449
  liftoff_velocity: 0.46739445072776009
provenance:
  command: rcbf gait library --clearance-floor 0.06 --descent-rate 0.1 --speed-min 0.3 --friction 0.5 --torso-max 0.6 --step-first 0.3 --step-spacing 0.05 --step-count 8 --max-seconds 60 --height-min -0.2 --height-max 0.2 --height-spacing 0.05 --out gaits/heights_grid/m0 (step 0.45 m, degree 5, built-in initial guess)
  rcbf_version: 0.1.0
  git: 5f7d850-dirty
  date: 2026-12-22T10:31:34Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 245.388
  max_constraint_violation: 3.60996e-06
  feasible: true
  evaluations: 2142
  seconds: 0.399799
  nlopt_status: 3
  settings.step_length: 0.45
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
  constraint.periodicity: -3.60996e-06
  constraint.eigenvalue: -0.313683
  constraint.phase_velocity: -3.4505
  constraint.torque_q31: -0.983105
  constraint.torque_q32: -0.989672
  constraint.torque_q41: -0.99393
  constraint.torque_q42: -0.963138
  constraint.normal_force: -0.390792
  constraint.friction+: -0.0389302
  constraint.friction-: -0.288608
  constraint.torso: -0.687476
  constraint.clearance: -0.0547447
  constraint.clearance_mid: -1.30597
  constraint.swing_descent: -4.15384
  constraint.impact_friction+: -0.848519
  constraint.impact_friction-: -0.0733058
  constraint.liftoff: -0.336182
  constraint.speed_min: -0.6775
