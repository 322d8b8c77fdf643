format: rcbf-gait-1
model:
  file: models/rabbit.yaml
  load_mass: 5
  load_position: 0.23999999999999999
  rotor_inertia: false
  femur_length: 0.40000000000000002
  tibia_length: 0.40000000000000002
phase:
  theta_plus: -0.16298654795719808
  theta_minus: 0.35187155498677991
bezier:
  degree: 5
  coefficients:
    q31: [-0.17564273754121906, 0.044387342195797486, 0.1135787854850329, 0.10262791600714183, 0.23147904337048542, 0.22404786200493829]
    q32: [0.22404786200493829, 0.10941482951742822, -0.29289906311182135, -0.81692253266358295, -0.46608478458655461, -0.17564273754121906]
    q41: [0.15644671271096111, -0.050507881527086906, 1.0471444810431288e-18, 0, 0.095714739850591188, 0.38678171950660239]
    q42: [0.38678171950660239, 0.80760682347777502, 1.8, 1.8, 0.96663980272945638, 0.15644671271096111]
properties:
  dtheta_plus: 0.98633760485963951
  step_length: 0.40000000000000002
  step_height: -0.050000000000000003
  step_duration: 0.60521309663535716
  speed: 0.6609242301988737
  max_abs_torque: 9.0294689064530154
  min_normal_force_mg: 0.20000040935498434
  max_friction_ratio: 0.50004070158811165
  swing_clearance_mid: 0.21291535960695754
  cost_of_transport: 0.12032468834311628
  torque_cost: 56.207133968385513
  zero_dynamics_eigenvalue: 0.48149542861778116
  impact_friction_ratio: 0.29107971320838838
  liftoff_velocity: 0.69273066733811695
provenance:
  command: rcbf gait library --clearance-floor 0.06 --descent-rate 0.1 --speed-min 0.3 --friction 0.5 --torso-max 0.6 --step-first 0.3 --step-spacing 0.05 --step-count 8 --max-seconds 60 --height-min -0.2 --height-max 0.2 --height-spacing 0.05 --out gaits/heights_grid/m5 (step 0.4 m, height -0.05 m, degree 5, started from rabbit_0.40.yaml)
  rcbf_version: 0.1.0
  git: 5f7d850-dirty
  date: 2026-12-22T10:32:23Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 56.2072
  max_constraint_violation: 8.09379e-06
  feasible: true
  evaluations: 698
  seconds: 0.267359
  nlopt_status: 3
  settings.step_length: 0.4
  settings.step_height: -0.05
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
  constraint.periodicity: 4.44455e-07
  constraint.eigenvalue: -0.418505
  constraint.phase_velocity: -9.00953
  constraint.torque_q31: -0.998342
  constraint.torque_q32: -0.996376
  constraint.torque_q41: -0.999218
  constraint.torque_q42: -0.997119
  constraint.normal_force: -6.92482e-07
  constraint.friction+: 8.09379e-06
  constraint.friction-: -0.200009
  constraint.torso: -0.884232
  constraint.clearance: 7.11869e-07
  constraint.corner_previous_front: -0.516752
  constraint.corner_current_front: -2.96282
  constraint.clearance_mid: -3.25831
  constraint.swing_descent: -4.28997
  constraint.impact_friction+: -0.759556
  constraint.impact_friction-: -0.200595
  constraint.liftoff: -0.429936
  constraint.speed_min: -1.20308
