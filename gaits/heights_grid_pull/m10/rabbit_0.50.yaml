format: rcbf-gait-1
model:
  file: models/rabbit.yaml
  load_mass: 10
  load_position: 0.23999999999999999
  rotor_inertia: false
  femur_length: 0.40000000000000002
  tibia_length: 0.40000000000000002
phase:
  theta_plus: -0.31503590384674235
  theta_minus: 0.32133274338590467
bezier:
  degree: 5
  coefficients:
    q31: [-0.54824676240163561, -0.6557616037934455, -0.28977245316345424, 0.27984460433114877, 0.016714235137078585, 0.14217653054941354]
    q32: [0.14217653054941354, 0.096767252374368798, -0.26465270608566771, -0.70659762936740222, -0.70343766177516853, -0.54824676240163561]
    q41: [0.130736698841069, 0.39011242541684066, 3.0704944337968387e-21, 0, 1.1858461261560205e-20, 0.022627407404264711]
    q42: [0.022627407404264711, 0.1273097363553897, 1.4551118663082452, 1.149182633426397, 0.16688065014012182, 0.130736698841069]
properties:
  dtheta_plus: 0.86993926949138112
  step_length: 0.5
  step_duration: 1.2151051149855405
  speed: 0.4114870341945272
  max_abs_torque: 37.517208526228323
  min_normal_force_mg: 0.84024963637110506
  max_friction_ratio: 0.49561285384410941
  swing_clearance_mid: 0.07733198863752283
  cost_of_transport: 0.10635276552688719
  torque_cost: 674.10266612493456
  zero_dynamics_eigenvalue: 0.63749527770348557
  impact_friction_ratio: 0.24530546388758784
  liftoff_velocity: 0.36767864544173534
provenance:
  command: rcbf gait library --clearance-floor 0.06 --descent-rate 0.1 --speed-min 0.3 --friction 0.5 --torso-max 0.6 --reach-r1 0.5 --touchdown-forward 0 --contact-pull-mass 200 --step-first 0.3 --step-spacing 0.05 --step-count 8 --max-seconds 60 --height-min -0.2 --height-max 0.2 --height-spacing 0.05 --out gaits/heights_grid_pull --loads 0,5,10,15,20 (load 10 kg) (step 0.5 m, degree 5, started from rabbit_0.45.yaml)
  rcbf_version: 0.1.0
  git: 36f80cc-dirty
  date: 2026-12-22T13:40:54Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 674.1
  max_constraint_violation: 3.386e-06
  feasible: true
  evaluations: 3077
  seconds: 0.675582
  nlopt_status: 3
  settings.step_length: 0.5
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
  constraint.periodicity: -1.69577e-06
  constraint.eigenvalue: -0.262505
  constraint.phase_velocity: -1.17528
  constraint.torque_q31: -0.937442
  constraint.torque_q32: -0.990983
  constraint.torque_q41: -0.984676
  constraint.torque_q42: -0.986691
  constraint.normal_force: -0.640249
  constraint.friction+: -0.00368562
  constraint.friction-: -0.320654
  constraint.torso: -0.65326
  constraint.contact_pull: 3.386e-06
  constraint.reach: -0.4
  constraint.clearance: 2.86947e-10
  constraint.clearance_mid: -0.54664
  constraint.swing_descent: -4.08485
  constraint.touchdown_forward: -8.46174e-10
  constraint.impact_friction+: -0.723845
  constraint.impact_friction-: -0.247361
  constraint.liftoff: -0.279935
  constraint.speed_min: -0.371648
