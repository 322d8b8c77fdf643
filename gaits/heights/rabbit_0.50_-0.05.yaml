format: rcbf-gait-1
model:
  file: models/rabbit.yaml
  load_mass: 0
  rotor_inertia: false
  femur_length: 0.40000000000000002
  tibia_length: 0.40000000000000002
phase:
  theta_plus: -0.21915987519631486
  theta_minus: 0.42239245884140941
bezier:
  degree: 5
  coefficients:
    q31: [-0.27338971856664979, -0.048126462270978637, 0.065709952556954027, 0.18507473082308851, 0.29518589383966976, 0.38273069050527075]
    q32: [0.38273069050527075, 0.34554827586561315, -0.14467752990286353, -0.71884822705370999, -0.59880841905854565, -0.27338971856664979]
    q41: [0.19177755792973683, 0.014519965521368444, 2.3905660755239914e-18, 2.5488849539311391e-19, 3.4073723803193051e-17, 0.16264140786134432]
    q42: [0.16264140786134432, 0.45304545978937583, 1.7999999999999994, 1.8, 1.1093786667433392, 0.19177755792973683]
properties:
  dtheta_plus: 1.1959039271897169
  step_length: 0.49999999999999994
  step_height: -0.050000000000000003
  step_duration: 0.67820427648625592
  speed: 0.73724100147300187
  max_abs_torque: 14.605434820871505
  min_normal_force_mg: 0.42926294900890616
  max_friction_ratio: 0.60001765860349765
  swing_clearance_mid: 0.21816582072778748
  cost_of_transport: 0.11259577120629505
  torque_cost: 64.711940230709871
  zero_dynamics_eigenvalue: 0.50073589569694055
  impact_friction_ratio: 0.39862453338889592
  liftoff_velocity: 0.65274901589040568
provenance:
  command: rcbf gait library --clearance-floor 0.06 --descent-rate 0.1 --step-first 0.3 --step-spacing 0.05 --step-count 8 --max-seconds 60 --height-min -0.2 --height-max 0.2 --height-spacing 0.05 --out gaits/heights (step 0.5 m, height -0.05 m, degree 5, started from rabbit_0.50.yaml)
  rcbf_version: 0.1.0
  git: 90ac1b8-dirty
  date: 2026-12-22T07:15:55Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 64.7118
  max_constraint_violation: 7.73969e-06
  feasible: true
  evaluations: 597
  seconds: 0.0941861
  nlopt_status: 3
  settings.step_length: 0.5
  settings.step_height: -0.05
  settings.stone_width: 0.05
  settings.corner_clearance: 0.02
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
  constraint.periodicity: -1.51155e-06
  constraint.eigenvalue: -0.399264
  constraint.phase_velocity: -10.9148
  constraint.torque_q31: -0.99532
  constraint.torque_q32: -0.997379
  constraint.torque_q41: -0.996897
  constraint.torque_q42: -0.990519
  constraint.normal_force: -0.229262
  constraint.friction+: 7.73969e-06
  constraint.friction-: -0.335713
  constraint.clearance: 6.99485e-07
  constraint.corner_previous_front: -0.643602
  constraint.corner_current_front: -3.05107
  constraint.clearance_mid: -3.36332
  constraint.swing_descent: -2.9707
  constraint.impact_friction+: -0.927639
  constraint.impact_friction-: -0.187061
  constraint.liftoff: -0.35401
