format: rcbf-gait-1
model:
  file: models/rabbit.yaml
  load_mass: 5
  load_position: 0.23999999999999999
  rotor_inertia: false
  femur_length: 0.40000000000000002
  tibia_length: 0.40000000000000002
phase:
  theta_plus: -0.41450852589261561
  theta_minus: 0.37753056753658437
bezier:
  degree: 5
  coefficients:
    q31: [-1.2053973939234541, -1.6913318718446992, -0.51438314219084658, 0.41690840513683919, -0.082853502017689859, -0.10579505768751446]
    q32: [-0.10579505768751446, -0.43687876366350498, -0.18994504000801909, -0.63821216426304239, -1.5, -1.2053973939234541]
    q41: [0.65334678886340836, 1.102690884469149, 6.7762635780344027e-21, 0, 1.0164395367051604e-20, 0.038220303249928929]
    q42: [0.038220303249928929, 0.18618479828318937, 1.8, 0.9778855141138415, 1.6408488824435712, 0.65334678886340836]
properties:
  dtheta_plus: 0.80441777621477417
  step_length: 0.59999999999999987
  step_height: 0.050000000000000003
  step_duration: 1.2637012506547933
  speed: 0.47479576338878099
  max_abs_torque: 61.918625150192241
  min_normal_force_mg: 0.64632372709730967
  max_friction_ratio: 0.49999939321375297
  swing_clearance_mid: 0.14609678133789139
  cost_of_transport: 0.30886641104058077
  torque_cost: 2060.6197074126721
  zero_dynamics_eigenvalue: 0.42014945120298924
  impact_friction_ratio: 0.3324438284870167
  liftoff_velocity: 0.22613238409671782
provenance:
  command: rcbf gait library --clearance-floor 0.06 --descent-rate 0.1 --speed-min 0.3 --friction 0.5 --torso-max 0.6 --step-first 0.3 --step-spacing 0.05 --step-count 8 --max-seconds 60 --height-min -0.2 --height-max 0.2 --height-spacing 0.05 --out gaits/heights_grid/m5 (step 0.6 m, height 0.05 m, degree 5, started from rabbit_0.60.yaml)
  rcbf_version: 0.1.0
  git: 5f7d850-dirty
  date: 2026-12-22T10:32:35Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 2060.61
  max_constraint_violation: 5.48484e-06
  feasible: true
  evaluations: 4008
  seconds: 1.5649
  nlopt_status: 3
  settings.step_length: 0.6
  settings.step_height: 0.05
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
  constraint.periodicity: -5.48484e-06
  constraint.eigenvalue: -0.479851
  constraint.phase_velocity: -2.26928
  constraint.torque_q31: -0.829831
  constraint.torque_q32: -0.97529
  constraint.torque_q41: -0.929621
  constraint.torque_q42: -0.981431
  constraint.normal_force: -0.446323
  constraint.friction+: 3.68197e-08
  constraint.friction-: -0.296846
  constraint.torso: 4.85664e-07
  constraint.clearance: -1.91322e-07
  constraint.corner_current_back: -2.51987
  constraint.corner_target_near: -2.17343e-07
  constraint.clearance_mid: -1.92194
  constraint.swing_descent: -8.57869
  constraint.impact_friction+: -0.789936
  constraint.impact_friction-: -0.159
  constraint.liftoff: -0.170991
  constraint.speed_min: -0.582718
