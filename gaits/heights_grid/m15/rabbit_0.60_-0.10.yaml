format: rcbf-gait-1
model:
  file: models/rabbit.yaml
  load_mass: 15
  load_position: 0.23999999999999999
  rotor_inertia: false
  femur_length: 0.40000000000000002
  tibia_length: 0.40000000000000002
phase:
  theta_plus: -0.22664107366915209
  theta_minus: 0.55556142876481629
bezier:
  degree: 5
  coefficients:
    q31: [-0.25865405592138913, -0.025030503951606581, 0.080622434657259059, 0.12866506999110935, 0.35552425380090691, 0.51584528392867901]
    q32: [0.51584528392867901, 0.41348019990500068, -0.13245826764310004, -0.84756465204537157, -0.69533635324437215, -0.25865405592138913]
    q41: [0.13944894385703124, -0.033867718346077852, 0, 0, 1.8375408680642909e-16, 0.15485526902483168]
    q42: [0.15485526902483168, 0.56816644818773576, 1.7999999999999963, 1.8, 1.2775005031746158, 0.13944894385703124]
properties:
  dtheta_plus: 1.2185303458676864
  step_length: 0.59999999999999987
  step_height: -0.10000000000000001
  step_duration: 0.69999746752364012
  speed: 0.85714595814553696
  max_abs_torque: 25.181829619567537
  min_normal_force_mg: 0.32084416922964698
  max_friction_ratio: 0.50002745480333666
  swing_clearance_mid: 0.23256268248276313
  cost_of_transport: 0.16758950847029039
  torque_cost: 108.68550962815124
  zero_dynamics_eigenvalue: 0.38724930740277369
  impact_friction_ratio: 0.32694906792271816
  liftoff_velocity: 0.71257176596356664
provenance:
  command: rcbf gait library --clearance-floor 0.06 --descent-rate 0.1 --speed-min 0.3 --friction 0.5 --torso-max 0.6 --reach-r1 0.5 --step-first 0.35 --step-spacing 0.05 --step-count 7 --max-seconds 60 --height-min -0.2 --height-max 0.2 --height-spacing 0.05 --out gaits/heights_grid/m15 --fallback gaits/heights_grid/m10 (step 0.6 m, height -0.1 m, degree 5, started from rabbit_0.60_-0.05.yaml)
  rcbf_version: 0.1.0
  git: 62c4aaf-dirty
  date: 2026-12-22T10:58:34Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 108.686
  max_constraint_violation: 8.83582e-06
  feasible: true
  evaluations: 665
  seconds: 0.132649
  nlopt_status: 3
  settings.step_length: 0.6
  settings.step_height: -0.1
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
  constraint.periodicity: 6.45278e-07
  constraint.eigenvalue: -0.512751
  constraint.phase_velocity: -14.5543
  constraint.torque_q31: -0.994642
  constraint.torque_q32: -0.993821
  constraint.torque_q41: -0.999251
  constraint.torque_q42: -0.971817
  constraint.normal_force: -0.120844
  constraint.friction+: 8.83582e-06
  constraint.friction-: -0.320853
  constraint.torso: -0.921367
  constraint.reach: -0.4
  constraint.clearance: 9.7757e-07
  constraint.corner_previous_front: -0.309836
  constraint.corner_current_front: -3.49518
  constraint.clearance_mid: -3.65125
  constraint.swing_descent: -2.99324
  constraint.impact_friction+: -0.786005
  constraint.impact_friction-: -0.164483
  constraint.liftoff: -0.299841
  constraint.speed_min: -1.85715
