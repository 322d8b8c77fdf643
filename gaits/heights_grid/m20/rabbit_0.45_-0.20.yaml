format: rcbf-gait-1
model:
  file: models/rabbit.yaml
  load_mass: 20
  load_position: 0.23999999999999999
  rotor_inertia: false
  femur_length: 0.40000000000000002
  tibia_length: 0.40000000000000002
phase:
  theta_plus: -0.10438935601715583
  theta_minus: 0.55282889303898597
bezier:
  degree: 5
  coefficients:
    q31: [-0.042104671191846951, 0.16342802718685318, -0.075928829380420684, 0.3391842151485705, 0.18380003936029907, 0.16105417422746848]
    q32: [0.16105417422746848, 0.0039527439995356295, -0.86876615977706362, -0.35686472875861958, -0.33398198832177561, -0.042104671191846951]
    q41: [0.11044779911399748, -0.16534136651304593, 3.8848107334634417e-18, 0.24277863993643545, 0.72434077344051562, 1.0185666063876504]
    q42: [1.0185666063876504, 1.40964485036239, 1.8, 1.8, 1.1687514744131298, 0.11044779911399748]
properties:
  dtheta_plus: 0.72277448241344933
  step_length: 0.45000000000000007
  step_height: -0.20000000000000001
  step_duration: 0.68536652807604814
  speed: 0.65658298379880631
  max_abs_torque: 35.701966375375825
  min_normal_force_mg: 0.19912738512461223
  max_friction_ratio: 0.27635144778902149
  swing_clearance_mid: 0.2399445658965724
  cost_of_transport: 0.34934795041757716
  torque_cost: 311.22088544882598
  zero_dynamics_eigenvalue: 0.22869450596848281
  impact_friction_ratio: 0.16089645192586777
  liftoff_velocity: 0.65656771007275139
provenance:
  command: rcbf gait library --clearance-floor 0.06 --descent-rate 0.1 --speed-min 0.3 --friction 0.5 --torso-max 0.6 --step-first 0.35 --step-spacing 0.05 --step-count 7 --max-seconds 60 --height-min -0.2 --height-max 0.2 --height-spacing 0.05 --out gaits/heights_grid/m20 (step 0.45 m, height -0.2 m, degree 5, started from rabbit_0.45_-0.15.yaml)
  rcbf_version: 0.1.0
  git: 5f7d850-dirty
  date: 2026-12-22T10:33:47Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 311.221
  max_constraint_violation: 6.36651e-06
  feasible: true
  evaluations: 673
  seconds: 0.116718
  nlopt_status: 3
  settings.step_length: 0.45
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
  constraint.periodicity: -2.08542e-06
  constraint.eigenvalue: -0.671305
  constraint.phase_velocity: -6.54324
  constraint.torque_q31: -0.99201
  constraint.torque_q32: -0.989893
  constraint.torque_q41: -0.987283
  constraint.torque_q42: -0.94335
  constraint.normal_force: 6.36651e-06
  constraint.friction+: -0.100869
  constraint.friction-: -0.0497085
  constraint.torso: -0.798922
  constraint.clearance: -1.24323e-06
  constraint.corner_previous_front: -0.056533
  constraint.corner_current_front: -3.94942
  constraint.clearance_mid: -3.79889
  constraint.swing_descent: -6.69307
  constraint.impact_friction+: -0.652505
  constraint.impact_friction-: -0.334798
  constraint.liftoff: -0.271078
  constraint.speed_min: -1.18861
