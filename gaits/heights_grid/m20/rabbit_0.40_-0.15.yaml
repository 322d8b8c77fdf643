format: rcbf-gait-1
model:
  file: models/rabbit.yaml
  load_mass: 20
  load_position: 0.23999999999999999
  rotor_inertia: false
  femur_length: 0.40000000000000002
  tibia_length: 0.40000000000000002
phase:
  theta_plus: -0.10653882837366202
  theta_minus: 0.45481639609835672
bezier:
  degree: 5
  coefficients:
    q31: [-0.066821936502929696, 0.14948771753336021, -0.10872349283644976, 0.20290008164119352, 0.11433881271832402, 0.090150189825284749]
    q32: [0.090150189825284749, -0.034395559939670278, -0.91765152999254085, -0.56503483141228095, -0.3579821011839861, -0.066821936502929696]
    q41: [0.10930543643620652, -0.12500727545261278, 0, 0.188335489852652, 0.61664089940206579, 0.9180716327238152]
    q42: [0.9180716327238152, 1.3123050650711912, 1.8, 1.8, 1.0275489602437133, 0.10930543643620652]
properties:
  dtheta_plus: 0.76228653658065082
  step_length: 0.39999999999999997
  step_height: -0.14999999999999999
  step_duration: 0.64190595314293286
  speed: 0.62314424417081571
  max_abs_torque: 21.670316129329528
  min_normal_force_mg: 0.19853865278693217
  max_friction_ratio: 0.25589454534016859
  swing_clearance_mid: 0.2249256033137445
  cost_of_transport: 0.29749042778182522
  torque_cost: 223.49722444870127
  zero_dynamics_eigenvalue: 0.2794374554332601
  impact_friction_ratio: 0.15929917407280486
  liftoff_velocity: 0.70879434938713048
provenance:
  command: rcbf gait library --clearance-floor 0.06 --descent-rate 0.1 --speed-min 0.3 --friction 0.5 --torso-max 0.6 --step-first 0.35 --step-spacing 0.05 --step-count 7 --max-seconds 60 --height-min -0.2 --height-max 0.2 --height-spacing 0.05 --out gaits/heights_grid/m20 (step 0.4 m, height -0.15 m, degree 5, started from rabbit_0.40_-0.10.yaml)
  rcbf_version: 0.1.0
  git: 5f7d850-dirty
  date: 2026-12-22T10:33:45Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 223.497
  max_constraint_violation: 2.42682e-06
  feasible: true
  evaluations: 818
  seconds: 0.133212
  nlopt_status: 3
  settings.step_length: 0.4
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
  constraint.periodicity: 2.36531e-07
  constraint.eigenvalue: -0.620563
  constraint.phase_velocity: -5.96108
  constraint.torque_q31: -0.996297
  constraint.torque_q32: -0.985862
  constraint.torque_q41: -0.989281
  constraint.torque_q42: -0.979129
  constraint.normal_force: 2.42682e-06
  constraint.friction+: -0.087458
  constraint.friction-: -0.103134
  constraint.torso: -0.842717
  constraint.clearance: -2.45555e-09
  constraint.corner_previous_front: -0.0810758
  constraint.corner_current_front: -3.70054
  constraint.clearance_mid: -3.49851
  constraint.swing_descent: -6.82361
  constraint.impact_friction+: -0.65109
  constraint.impact_friction-: -0.336459
  constraint.liftoff: -0.341485
  constraint.speed_min: -1.07715
