format: rcbf-gait-1
model:
  file: models/rabbit.yaml
  load_mass: 5
  load_position: 0.23999999999999999
  rotor_inertia: false
  femur_length: 0.40000000000000002
  tibia_length: 0.40000000000000002
phase:
  theta_plus: -0.21929774367938015
  theta_minus: 0.42194608557268853
bezier:
  degree: 5
  coefficients:
    q31: [-0.25980813581514084, -0.019226547948792611, 0.070911953136116382, 0.14178166960567842, 0.28880888284840317, 0.3946102930215854]
    q32: [0.3946102930215854, 0.36978756469917157, -0.1386510767629516, -0.77031462796907813, -0.61959329781596462, -0.25980813581514084]
    q41: [0.17970282209857916, -0.0127483671787883, 0, 0, 3.7601963050545731e-17, 0.15335362292926405]
    q42: [0.15335362292926405, 0.43509651109870906, 1.7999999999999996, 1.8, 1.1534954851549533, 0.17970282209857916]
properties:
  dtheta_plus: 1.1992665818054742
  step_length: 0.49999999999999994
  step_height: -0.050000000000000003
  step_duration: 0.67929031605911105
  speed: 0.73606231117902543
  max_abs_torque: 17.174602783730343
  min_normal_force_mg: 0.54117432645347352
  max_friction_ratio: 0.50001421888451991
  swing_clearance_mid: 0.21871599986203821
  cost_of_transport: 0.12655656241115476
  torque_cost: 71.616266306987143
  zero_dynamics_eigenvalue: 0.51220131471269537
  impact_friction_ratio: 0.37619494261966241
  liftoff_velocity: 0.64985493587542709
provenance:
  command: rcbf gait library --clearance-floor 0.06 --descent-rate 0.1 --speed-min 0.3 --friction 0.5 --torso-max 0.6 --step-first 0.3 --step-spacing 0.05 --step-count 8 --max-seconds 60 --height-min -0.2 --height-max 0.2 --height-spacing 0.05 --out gaits/heights_grid/m5 (step 0.5 m, height -0.05 m, degree 5, started from rabbit_0.50.yaml)
  rcbf_version: 0.1.0
  git: 5f7d850-dirty
  date: 2026-12-22T10:32:31Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 71.6163
  max_constraint_violation: 7.66039e-06
  feasible: true
  evaluations: 647
  seconds: 0.161693
  nlopt_status: 3
  settings.step_length: 0.5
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
  constraint.periodicity: 6.29464e-07
  constraint.eigenvalue: -0.387799
  constraint.phase_velocity: -10.7061
  constraint.torque_q31: -0.997874
  constraint.torque_q32: -0.997306
  constraint.torque_q41: -0.999188
  constraint.torque_q42: -0.98689
  constraint.normal_force: -0.341175
  constraint.friction+: 7.66039e-06
  constraint.friction-: -0.289685
  constraint.torso: -0.911915
  constraint.clearance: 9.70558e-07
  constraint.corner_previous_front: -0.638839
  constraint.corner_current_front: -3.10777
  constraint.clearance_mid: -3.37432
  constraint.swing_descent: -2.81005
  constraint.impact_friction+: -0.820084
  constraint.impact_friction-: -0.115877
  constraint.liftoff: -0.34947
  constraint.speed_min: -1.45354
