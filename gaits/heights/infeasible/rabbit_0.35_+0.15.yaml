format: rcbf-gait-1
model:
  file: models/rabbit.yaml
  load_mass: 0
  rotor_inertia: false
  femur_length: 0.40000000000000002
  tibia_length: 0.40000000000000002
phase:
  theta_plus: -0.4081196420908566
  theta_minus: 0.098111743665704881
bezier:
  degree: 5
  coefficients:
    q31: [-1.5435303708721935, -2.8874688270184992, -1.5, 0.48565002726045736, 0.37997762893671827, -0.69379569275971908]
    q32: [-0.69379569275971908, -2.1789793498307435, 0.82297188177778458, -1.2816663352824158, -1.31708243847211, -1.5435303708721935]
    q41: [1.0708214575626738, 1.2249649226401855, 0, 0, 0.036233662174248671, 0.38381487285084798]
    q42: [0.38381487285084798, 0.80667829008524339, 1.8, 1.682740204053139, 1.8, 1.0708214575626738]
properties:
  dtheta_plus: 0.32832825128001819
  step_length: 0.35000000000000014
  step_height: 0.14999999999999999
  step_duration: 129089.71853125293
  speed: 2.7112926109236524e-06
  max_abs_torque: 254795498.01505896
  min_normal_force_mg: -473768.65035430901
  max_friction_ratio: 893.98547651997433
  swing_clearance_mid: 0.28460668538213346
  cost_of_transport: 23233.031368750257
  torque_cost: 2957705857926.2026
  zero_dynamics_eigenvalue: 886785.34211546846
  impact_friction_ratio: 0.19515360629164971
  liftoff_velocity: 0.12368022207784241
provenance:
  command: rcbf gait library --clearance-floor 0.06 --descent-rate 0.1 --step-first 0.3 --step-spacing 0.05 --step-count 8 --max-seconds 60 --height-min -0.2 --height-max 0.2 --height-spacing 0.05 --out gaits/heights (step 0.35 m, height 0.15 m, degree 5, started from rabbit_0.35_+0.10.yaml)
  rcbf_version: 0.1.0
  git: 90ac1b8-dirty
  date: 2026-12-22T07:15:50Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 1.15737e+17
  max_constraint_violation: 4.81086e+10
  feasible: false
  evaluations: 7130
  seconds: 1.27685
  nlopt_status: 3
  settings.step_length: 0.35
  settings.step_height: 0.15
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
  constraint.periodicity: -39462.6
  constraint.eigenvalue: 886784
  constraint.phase_velocity: 1.67402e+08
  constraint.torque_q31: 4.81086e+10
  constraint.torque_q32: 2.01004e+10
  constraint.torque_q41: 1.13146e+10
  constraint.torque_q42: 1.03466e+09
  constraint.normal_force: 15960.3
  constraint.friction+: 88225.9
  constraint.friction-: 17736.7
  constraint.clearance: 0.0871735
  constraint.corner_current_back: -4.52429
  constraint.corner_target_near: -2.53493
  constraint.clearance_mid: -4.69213
  constraint.swing_descent: -26.9298
  constraint.impact_friction+: -0.397351
  constraint.impact_friction-: -0.780431
  constraint.liftoff: -0.288847
