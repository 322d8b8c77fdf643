format: rcbf-gait-1
model:
  file: models/rabbit.yaml
  load_mass: 5
  load_position: 0.23999999999999999
  rotor_inertia: false
  femur_length: 0.40000000000000002
  tibia_length: 0.40000000000000002
phase:
  theta_plus: -0.2192978516622478
  theta_minus: 0.42194598316899939
bezier:
  degree: 5
  coefficients:
    q31: [-0.25980985579983418, -0.019225399015535799, 0.070913782857675869, 0.14177361548320347, 0.28880494005033525, 0.39460772058543592]
    q32: [0.39460772058543592, 0.36978668899022854, -0.13865746833198578, -0.77032916969212961, -0.61959707973428946, -0.25980985579983418]
    q41: [0.17970222892766163, -0.012749551194758346, 1.7052731991919591e-17, 2.5973630052842679e-17, 9.5426334790975451e-17, 0.15335474581961583]
    q42: [0.15335474581961583, 0.4350993589975834, 1.8, 1.8, 1.153488908541294, 0.17970222892766163]
properties:
  dtheta_plus: 1.199269902279992
  step_length: 0.5
  step_height: -0.050000000000000003
  step_duration: 0.67929149735760452
  speed: 0.73606103115520261
  max_abs_torque: 17.174226999872268
  min_normal_force_mg: 0.54116976665090299
  max_friction_ratio: 0.50001422080066094
  swing_clearance_mid: 0.21871475481415312
  cost_of_transport: 0.12655662764502967
  torque_cost: 71.616268014963367
  zero_dynamics_eigenvalue: 0.5121988206765995
  impact_friction_ratio: 0.37619257898108921
  liftoff_velocity: 0.64985769159863327
provenance:
  command: rcbf gait library --clearance-floor 0.06 --descent-rate 0.1 --speed-min 0.3 --friction 0.5 --torso-max 0.6 --reach-r1 0.5 --step-first 0.3 --step-spacing 0.05 --step-count 8 --max-seconds 60 --height-min -0.2 --height-max 0.2 --height-spacing 0.05 --out gaits/heights_grid --loads 0,5,10,15,20 (load 5 kg) (step 0.5 m, height -0.05 m, degree 5, started from rabbit_0.50.yaml)
  rcbf_version: 0.1.0
  git: 1323ce1-dirty
  date: 2026-12-22T11:14:22Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 71.6163
  max_constraint_violation: 7.66121e-06
  feasible: true
  evaluations: 630
  seconds: 0.101322
  nlopt_status: 3
  settings.step_length: 0.5
  settings.step_height: -0.05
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
  constraint.periodicity: 6.32266e-07
  constraint.eigenvalue: -0.387801
  constraint.phase_velocity: -10.706
  constraint.torque_q31: -0.997874
  constraint.torque_q32: -0.997306
  constraint.torque_q41: -0.999188
  constraint.torque_q42: -0.986891
  constraint.normal_force: -0.34117
  constraint.friction+: 7.66121e-06
  constraint.friction-: -0.289687
  constraint.torso: -0.911916
  constraint.reach: -0.4
  constraint.clearance: 9.70388e-07
  constraint.corner_previous_front: -0.638816
  constraint.corner_current_front: -3.10777
  constraint.clearance_mid: -3.3743
  constraint.swing_descent: -2.81007
  constraint.impact_friction+: -0.820083
  constraint.impact_friction-: -0.115879
  constraint.liftoff: -0.34947
  constraint.speed_min: -1.45353
