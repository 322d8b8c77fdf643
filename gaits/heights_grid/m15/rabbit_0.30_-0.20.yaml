format: rcbf-gait-1
model:
  file: models/rabbit.yaml
  load_mass: 15
  load_position: 0.23999999999999999
  rotor_inertia: false
  femur_length: 0.40000000000000002
  tibia_length: 0.40000000000000002
phase:
  theta_plus: -0.028004017146283582
  theta_minus: 0.4339531306465943
bezier:
  degree: 5
  coefficients:
    q31: [0.1543806598720599, 0.3109277503609833, 0.21724179010333536, 0.49742103786482267, 0.23026815612060605, 0.055643665110144541]
    q32: [0.055643665110144541, -0.080737215653127969, -0.41752072473907587, 0.041394694624157173, 0.063951317918966757, 0.1543806598720599]
    q41: [0.078611714890413312, -0.16667125353533846, 2.9667132040634923e-12, 0.29763133602357095, 0.83407521961566744, 1.2]
    q42: [1.2, 1.5205908220554227, 1.7999999999999905, 1.6644945330602503, 0.89358575670948792, 0.078611714890413312]
properties:
  dtheta_plus: 0.6203042724811626
  step_length: 0.3000000000000001
  step_height: -0.20000000000000001
  step_duration: 0.49713687842735449
  speed: 0.60345553310995903
  max_abs_torque: 20.277541185449699
  min_normal_force_mg: 0.19972528993667879
  max_friction_ratio: 0.41061055938585561
  swing_clearance_mid: 0.24030811475955505
  cost_of_transport: 0.50405364875012615
  torque_cost: 521.36843325238192
  zero_dynamics_eigenvalue: 0.30088160094675481
  impact_friction_ratio: 0.10176266892072139
  liftoff_velocity: 0.63442009785941733
provenance:
  command: rcbf gait library --clearance-floor 0.06 --descent-rate 0.1 --speed-min 0.3 --friction 0.5 --torso-max 0.6 --reach-r1 0.5 --step-first 0.3 --step-spacing 0.05 --step-count 8 --max-seconds 60 --height-min -0.2 --height-max 0.2 --height-spacing 0.05 --out gaits/heights_grid --loads 0,5,10,15,20 (load 15 kg) (step 0.3 m, height -0.2 m, degree 5, started from gaits/heights_grid/m10/rabbit_0.30_-0.20.yaml)
  rcbf_version: 0.1.0
  git: 1323ce1-dirty
  date: 2026-12-22T11:14:36Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 521.367
  max_constraint_violation: 7.1894e-06
  feasible: true
  evaluations: 477
  seconds: 0.0800116
  nlopt_status: 3
  settings.step_length: 0.3
  settings.step_height: -0.2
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
  constraint.periodicity: -2.81483e-06
  constraint.eigenvalue: -0.599118
  constraint.phase_velocity: -7.5908
  constraint.torque_q31: -0.987329
  constraint.torque_q32: -0.982109
  constraint.torque_q41: -0.983793
  constraint.torque_q42: -0.981884
  constraint.normal_force: 7.1894e-06
  constraint.friction+: -0.117183
  constraint.friction-: -0.0178768
  constraint.torso: -0.52321
  constraint.reach: -0.4
  constraint.clearance: -1.01234e-06
  constraint.corner_previous_front: -0.200798
  constraint.corner_current_front: -1.50853
  constraint.clearance_mid: -3.80616
  constraint.swing_descent: -10.7138
  constraint.impact_friction+: -0.598671
  constraint.impact_friction-: -0.396191
  constraint.liftoff: -0.36468
  constraint.speed_min: -1.01152
