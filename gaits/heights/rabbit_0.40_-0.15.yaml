format: rcbf-gait-1
model:
  file: models/rabbit.yaml
  load_mass: 0
  rotor_inertia: false
  femur_length: 0.40000000000000002
  tibia_length: 0.40000000000000002
phase:
  theta_plus: -0.10757614728063675
  theta_minus: 0.45471867712634922
bezier:
  degree: 5
  coefficients:
    q31: [-0.043909441160965734, 0.1710141487577132, 0.10400518667560643, 0.2721246134066142, 0.16107140073923842, 0.13242450024338098]
    q32: [0.13242450024338098, 0.048257692546693196, -0.51503570349589034, -0.45921744394793745, -0.2807626248462346, -0.043909441160965734]
    q41: [0.15425864323393601, -0.076926011738306543, 9.6660885311598593e-18, 0.23640177025082881, 0.64609271292845205, 0.92618040923921441]
    q42: [0.92618040923921441, 1.2399003943036715, 1.8, 1.8, 0.97742198877439479, 0.15425864323393601]
properties:
  dtheta_plus: 0.8252576901934251
  step_length: 0.40000000000000002
  step_height: -0.14999999999999999
  step_duration: 0.61199190254244806
  speed: 0.65360341916003672
  max_abs_torque: 16.210877477084306
  min_normal_force_mg: 0.1980452374709129
  max_friction_ratio: 0.26705853851761885
  swing_clearance_mid: 0.22946953829159084
  cost_of_transport: 0.22765055047997948
  torque_cost: 151.58359255051963
  zero_dynamics_eigenvalue: 0.28010825960977814
  impact_friction_ratio: 0.20395616490589716
  liftoff_velocity: 0.69020307415826143
provenance:
  command: rcbf gait library --clearance-floor 0.06 --descent-rate 0.1 --step-first 0.3 --step-spacing 0.05 --step-count 8 --max-seconds 60 --height-min -0.2 --height-max 0.2 --height-spacing 0.05 --out gaits/heights (step 0.4 m, height -0.15 m, degree 5, started from rabbit_0.40_-0.10.yaml)
  rcbf_version: 0.1.0
  git: 90ac1b8-dirty
  date: 2026-12-22T07:15:52Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 151.583
  max_constraint_violation: 9.32563e-06
  feasible: true
  evaluations: 699
  seconds: 0.116423
  nlopt_status: 3
  settings.step_length: 0.4
  settings.step_height: -0.15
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
  constraint.periodicity: -9.32563e-06
  constraint.eigenvalue: -0.619892
  constraint.phase_velocity: -8.44218
  constraint.torque_q31: -0.997568
  constraint.torque_q32: -0.992379
  constraint.torque_q41: -0.992466
  constraint.torque_q42: -0.98832
  constraint.normal_force: 2.91001e-06
  constraint.friction+: -0.0859268
  constraint.friction-: -0.137366
  constraint.clearance: -2.05371e-07
  constraint.corner_previous_front: -0.139244
  constraint.corner_current_front: -3.26522
  constraint.clearance_mid: -3.58939
  constraint.swing_descent: -7.06216
  constraint.impact_friction+: -0.787739
  constraint.impact_friction-: -0.388055
  constraint.liftoff: -0.331733
