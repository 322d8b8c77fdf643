format: rcbf-gait-1
model:
  file: models/rabbit.yaml
  load_mass: 0
  rotor_inertia: false
  femur_length: 0.40000000000000002
  tibia_length: 0.40000000000000002
phase:
  theta_plus: -0.079927515744401462
  theta_minus: 0.44853968864667093
bezier:
  degree: 5
  coefficients:
    q31: [0.053485374322150531, 0.2530777798655417, 0.17501103538123913, 0.37455920495089157, 0.14447822814508168, 0.061004231537322179]
    q32: [0.061004231537322179, -0.076834113977059942, -0.48781354766937762, -0.18683249596892301, -0.14912085077145854, 0.053485374322150531]
    q41: [0.15810330564819819, -0.1809907288126465, 4.0744296466181575e-17, 0.39927522667577503, 0.89545196417520223, 1.2]
    q42: [1.2, 1.5173770553060266, 1.8, 1.8, 1.032004994509405, 0.15810330564819819]
properties:
  dtheta_plus: 0.56800430464962404
  step_length: 0.35000000000000003
  step_height: -0.20000000000000001
  step_duration: 0.68672459018439946
  speed: 0.50966574519490837
  max_abs_torque: 25.344085998476153
  min_normal_force_mg: 0.19891249134548483
  max_friction_ratio: 0.21874667555173985
  swing_clearance_mid: 0.24566905433366343
  cost_of_transport: 0.36997442878159986
  torque_cost: 305.0157330640385
  zero_dynamics_eigenvalue: 0.21342542200476836
  impact_friction_ratio: 0.16252297554189304
  liftoff_velocity: 0.58914920950336014
provenance:
  command: rcbf gait library --clearance-floor 0.06 --descent-rate 0.1 --speed-min 0.3 --friction 0.5 --torso-max 0.6 --step-first 0.3 --step-spacing 0.05 --step-count 8 --max-seconds 60 --height-min -0.2 --height-max 0.2 --height-spacing 0.05 --out gaits/heights_grid/m0 (step 0.35 m, height -0.2 m, degree 5, started from rabbit_0.35_-0.15.yaml)
  rcbf_version: 0.1.0
  git: 5f7d850-dirty
  date: 2026-12-22T10:31:47Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 305.016
  max_constraint_violation: 3.682e-06
  feasible: true
  evaluations: 799
  seconds: 0.206475
  nlopt_status: 3
  settings.step_length: 0.35
  settings.step_height: -0.2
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
  constraint.periodicity: -1.30428e-06
  constraint.eigenvalue: -0.686575
  constraint.phase_velocity: -4.30936
  constraint.torque_q31: -0.994402
  constraint.torque_q32: -0.99496
  constraint.torque_q41: -0.988361
  constraint.torque_q42: -0.971452
  constraint.normal_force: 3.682e-06
  constraint.friction+: -0.0996658
  constraint.friction-: -0.0842018
  constraint.torso: -0.592844
  constraint.clearance: -1.00688e-06
  constraint.corner_previous_front: -0.195205
  constraint.corner_current_front: -2.9595
  constraint.clearance_mid: -3.91338
  constraint.swing_descent: -9.14129
  constraint.impact_friction+: -0.653943
  constraint.impact_friction-: -0.333106
  constraint.liftoff: -0.291145
  constraint.speed_min: -0.698887
