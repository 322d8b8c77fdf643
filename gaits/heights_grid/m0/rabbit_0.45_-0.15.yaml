format: rcbf-gait-1
model:
  file: models/rabbit.yaml
  load_mass: 0
  rotor_inertia: false
  femur_length: 0.40000000000000002
  tibia_length: 0.40000000000000002
phase:
  theta_plus: -0.11801878467417666
  theta_minus: 0.50628549874271833
bezier:
  degree: 5
  coefficients:
    q31: [-0.047108439094604632, 0.16419523541393552, 0.15170535344062736, 0.35172399870428889, 0.25109392900769301, 0.24468510905943394]
    q32: [0.24468510905943394, 0.16239055226816596, -0.37519248999582422, -0.43285016763970885, -0.28984559807605381, -0.047108439094604632]
    q41: [0.15134293162678308, -0.05067955960861964, 1.0469936032993991e-17, 0.14379118853095554, 0.55174927689467146, 0.81636440215249584]
    q42: [0.81636440215249584, 1.1345627440210388, 1.8, 1.8, 1.0177818207045501, 0.15134293162678308]
properties:
  dtheta_plus: 0.9494500691862976
  step_length: 0.4499999999999999
  step_height: -0.14999999999999999
  step_duration: 0.5971749821032506
  speed: 0.75354797753767189
  max_abs_torque: 19.393980145419164
  min_normal_force_mg: 0.19672265369035813
  max_friction_ratio: 0.36716371468208481
  swing_clearance_mid: 0.23446785580802909
  cost_of_transport: 0.19774153923811802
  torque_cost: 132.1000587700523
  zero_dynamics_eigenvalue: 0.29512355754887076
  impact_friction_ratio: 0.23184422378747183
  liftoff_velocity: 0.71869341144539811
provenance:
  command: rcbf gait library --clearance-floor 0.06 --descent-rate 0.1 --speed-min 0.3 --friction 0.5 --torso-max 0.6 --step-first 0.3 --step-spacing 0.05 --step-count 8 --max-seconds 60 --height-min -0.2 --height-max 0.2 --height-spacing 0.05 --out gaits/heights_grid/m0 (step 0.45 m, height -0.15 m, degree 5, started from rabbit_0.45_-0.10.yaml)
  rcbf_version: 0.1.0
  git: 5f7d850-dirty
  date: 2026-12-22T10:31:52Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 132.1
  max_constraint_violation: 7.27649e-06
  feasible: true
  evaluations: 613
  seconds: 0.169829
  nlopt_status: 3
  settings.step_length: 0.45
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
  constraint.periodicity: -7.27649e-06
  constraint.eigenvalue: -0.604876
  constraint.phase_velocity: -12.3157
  constraint.torque_q31: -0.997514
  constraint.torque_q32: -0.993984
  constraint.torque_q41: -0.989816
  constraint.torque_q42: -0.983283
  constraint.normal_force: 2.95263e-06
  constraint.friction+: -0.0416202
  constraint.friction-: -0.12514
  constraint.torso: -0.755411
  constraint.clearance: -1.32635e-07
  constraint.corner_previous_front: -0.12844
  constraint.corner_current_front: -3.33271
  constraint.clearance_mid: -3.68936
  constraint.swing_descent: -6.14663
  constraint.impact_friction+: -0.712934
  constraint.impact_friction-: -0.261227
  constraint.liftoff: -0.320627
  constraint.speed_min: -1.51184
