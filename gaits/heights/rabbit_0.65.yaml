format: rcbf-gait-1
model:
  file: models/rabbit.yaml
  load_mass: 0
  rotor_inertia: false
  femur_length: 0.40000000000000002
  tibia_length: 0.40000000000000002
phase:
  theta_plus: -0.39391995346426739
  theta_minus: 0.45458535528115257
bezier:
  degree: 5
  coefficients:
    q31: [-1.1930631719091176, -1.6318905627176357, -0.69617815285487117, 0.40582205444002467, -0.16956073608610642, -0.1188704945138806]
    q32: [-0.1188704945138806, -0.48670945369693219, -0.48408023122876753, -0.31386441109740487, -1.5, -1.1930631719091176]
    q41: [0.46638843012526199, 0.82888466249158488, 0, 0, 3.9969367198562297e-20, 0.015013692825627967]
    q42: [0.015013692825627967, 0.19888035989949837, 1.3819117586774832, 1.7449841197899632, 1.7061315475186163, 0.46638843012526199]
properties:
  dtheta_plus: 0.88535730813822833
  step_length: 0.65000000000000002
  step_duration: 1.1493961153138135
  speed: 0.5655143525715971
  max_abs_torque: 44.962079107458088
  min_normal_force_mg: 0.38462289592097376
  max_friction_ratio: 0.59999997769281077
  swing_clearance_mid: 0.21260423625407271
  cost_of_transport: 0.22398135514023926
  torque_cost: 913.06874001079939
  zero_dynamics_eigenvalue: 0.37756701843525903
  impact_friction_ratio: 0.49038949560741674
  liftoff_velocity: 0.38306172298399066
provenance:
  command: rcbf gait library --clearance-floor 0.06 --descent-rate 0.1 --step-first 0.3 --step-spacing 0.05 --step-count 8 --max-seconds 60 --height-min -0.2 --height-max 0.2 --height-spacing 0.05 --out gaits/heights (step 0.65 m, degree 5, started from rabbit_0.60.yaml)
  rcbf_version: 0.1.0
  git: 90ac1b8-dirty
  date: 2026-12-22T07:15:43Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 913.067
  max_constraint_violation: 1.48299e-06
  feasible: true
  evaluations: 2125
  seconds: 0.338914
  nlopt_status: 3
  settings.step_length: 0.65
  settings.speed: free
  settings.degree: 5
  settings.torque_limit: 150
  settings.min_normal_fraction: 0.2
  settings.friction: 0.6
  settings.clearance_mid: 0.05
  settings.clearance_floor: 0.06
  settings.max_eigenvalue: 0.9
  settings.samples: 26
  settings.steps: 100
  settings.final_steps: 400
  settings.final_samples: 201
  constraint.periodicity: -1.48299e-06
  constraint.eigenvalue: -0.522433
  constraint.phase_velocity: -4.93026
  constraint.torque_q31: -0.911493
  constraint.torque_q32: -0.930604
  constraint.torque_q41: -0.991352
  constraint.torque_q42: -0.98855
  constraint.normal_force: -0.184623
  constraint.friction+: 5.3999e-08
  constraint.friction-: -0.404142
  constraint.clearance: -0.143477
  constraint.clearance_mid: -3.25208
  constraint.swing_descent: -5.20464
  constraint.impact_friction+: -0.979008
  constraint.impact_friction-: -0.098414
  constraint.liftoff: -0.22882
