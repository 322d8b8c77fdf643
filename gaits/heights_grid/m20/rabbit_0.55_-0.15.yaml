format: rcbf-gait-1
model:
  file: models/rabbit.yaml
  load_mass: 20
  load_position: 0.23999999999999999
  rotor_inertia: false
  femur_length: 0.40000000000000002
  tibia_length: 0.40000000000000002
phase:
  theta_plus: -0.15377597230044918
  theta_minus: 0.58957404117558176
bezier:
  degree: 5
  coefficients:
    q31: [-0.12061819526077297, 0.097815648054473237, 0.012378644124090961, 0.28522405242473642, 0.32781566921436645, 0.40045221372984008]
    q32: [0.40045221372984008, 0.27188227042203816, -0.49143866278493714, -0.65084096797585134, -0.48286103637318795, -0.12061819526077297]
    q41: [0.11259048522225444, -0.066763975035880871, 0, 0, 0.31993035257274705, 0.55714969419309024]
    q42: [0.55714969419309024, 0.97975921089762918, 1.8, 1.8, 1.2164757521520309, 0.11259048522225444]
properties:
  dtheta_plus: 1.0982610082732811
  step_length: 0.55000000000000004
  step_height: -0.14999999999999999
  step_duration: 0.61705122933856305
  speed: 0.89133604123852506
  max_abs_torque: 33.348346216059618
  min_normal_force_mg: 0.19870545067694004
  max_friction_ratio: 0.35598266870402917
  swing_clearance_mid: 0.23498294794438024
  cost_of_transport: 0.21479051257029841
  torque_cost: 146.49590341375441
  zero_dynamics_eigenvalue: 0.3171512831809436
  impact_friction_ratio: 0.23221146282180682
  liftoff_velocity: 0.77353911034725986
provenance:
  command: rcbf gait library --clearance-floor 0.06 --descent-rate 0.1 --speed-min 0.3 --friction 0.5 --torso-max 0.6 --step-first 0.35 --step-spacing 0.05 --step-count 7 --max-seconds 60 --height-min -0.2 --height-max 0.2 --height-spacing 0.05 --out gaits/heights_grid/m20 (step 0.55 m, height -0.15 m, degree 5, started from rabbit_0.55_-0.10.yaml)
  rcbf_version: 0.1.0
  git: 5f7d850-dirty
  date: 2026-12-22T10:33:51Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 146.496
  max_constraint_violation: 4.99893e-06
  feasible: true
  evaluations: 562
  seconds: 0.0955101
  nlopt_status: 3
  settings.step_length: 0.55
  settings.step_height: -0.15
  settings.stone_width: 0.05
  settings.corner_clearance: 0.02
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
  constraint.periodicity: -4.99893e-06
  constraint.eigenvalue: -0.582849
  constraint.phase_velocity: -15.9702
  constraint.torque_q31: -0.996923
  constraint.torque_q32: -0.991636
  constraint.torque_q41: -0.990443
  constraint.torque_q42: -0.950573
  constraint.normal_force: 4.41273e-06
  constraint.friction+: -0.0569079
  constraint.friction-: -0.137424
  constraint.torso: -0.850912
  constraint.clearance: 4.83539e-08
  constraint.corner_previous_front: -0.0790222
  constraint.corner_current_front: -3.74391
  constraint.clearance_mid: -3.69966
  constraint.swing_descent: -4.47531
  constraint.impact_friction+: -0.713234
  constraint.impact_friction-: -0.260848
  constraint.liftoff: -0.306343
  constraint.speed_min: -1.97113
