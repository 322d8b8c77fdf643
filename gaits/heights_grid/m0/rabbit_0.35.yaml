format: rcbf-gait-1
model:
  file: models/rabbit.yaml
  load_mass: 0
  rotor_inertia: false
  femur_length: 0.40000000000000002
  tibia_length: 0.40000000000000002
phase:
  theta_plus: -0.20047983218683127
  theta_minus: 0.24326308700623797
bezier:
  degree: 5
  coefficients:
    q31: [-0.38488258441237, -0.18135908482263902, -0.080023150745549276, 0.10380226515119427, 0.087517768737597618, 0.15479770741932797]
    q32: [0.15479770741932797, 0.15752049961247122, -0.19300473611903124, -0.7175864806309582, -0.71220382094212686, -0.38488258441237]
    q41: [0.29633974031909466, 0.078703630113932249, 7.1369941584752464e-20, 2.1581850175833637e-20, 2.3762257317147248e-19, 0.10446499504183726]
    q42: [0.10446499504183726, 0.25795168519361605, 1.3006618154827108, 1.8, 1.1444218122670236, 0.29633974031909466]
properties:
  dtheta_plus: 0.89693013290513024
  step_length: 0.34999999999999987
  step_duration: 0.7742152819107575
  speed: 0.45207064259465723
  max_abs_torque: 14.120115333058839
  min_normal_force_mg: 0.70517946290509725
  max_friction_ratio: 0.35155297893071852
  swing_clearance_mid: 0.159381944127932
  cost_of_transport: 0.128861113973434
  torque_cost: 109.66184782552276
  zero_dynamics_eigenvalue: 0.67501747737455586
  impact_friction_ratio: 0.38262465306884069
  liftoff_velocity: 0.443011771853697
provenance:
  command: rcbf gait library --clearance-floor 0.06 --descent-rate 0.1 --speed-min 0.3 --friction 0.5 --torso-max 0.6 --step-first 0.3 --step-spacing 0.05 --step-count 8 --max-seconds 60 --height-min -0.2 --height-max 0.2 --height-spacing 0.05 --out gaits/heights_grid/m0 (step 0.35 m, degree 5, started from rabbit_0.40.yaml)
  rcbf_version: 0.1.0
  git: 5f7d850-dirty
  date: 2026-12-22T10:31:34Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 109.661
  max_constraint_violation: 4.19148e-06
  feasible: true
  evaluations: 583
  seconds: 0.0938609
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
  constraint.periodicity: -4.19148e-06
  constraint.eigenvalue: -0.224983
  constraint.phase_velocity: -3.10311
  constraint.torque_q31: -0.991139
  constraint.torque_q32: -0.995461
  constraint.torque_q41: -0.997072
  constraint.torque_q42: -0.99429
  constraint.normal_force: -0.505177
  constraint.friction+: -0.108891
  constraint.friction-: -0.26518
  constraint.torso: -0.93094
  constraint.clearance: -5.46844e-07
  constraint.clearance_mid: -2.18764
  constraint.swing_descent: -4.42947
  constraint.impact_friction+: -0.824342
  constraint.impact_friction-: -0.109625
  constraint.liftoff: -0.38296
  constraint.speed_min: -0.506927
