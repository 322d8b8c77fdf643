format: rcbf-gait-1
model:
  file: models/rabbit.yaml
  load_mass: 10
  load_position: 0.23999999999999999
  rotor_inertia: false
  femur_length: 0.40000000000000002
  tibia_length: 0.40000000000000002
phase:
  theta_plus: -0.33327677641554554
  theta_minus: 0.25227525765925995
bezier:
  degree: 5
  coefficients:
    q31: [-0.97099393520456956, -1.0559232572100761, -0.47855592971516148, 0.36756169659763877, -0.17803485674619213, -0.14141394506595625]
    q32: [-0.14141394506595625, -0.33335581042474927, -0.31067438031836464, -0.77994300039411202, -1.5, -0.97099393520456956]
    q41: [0.5861431858840519, 0.61032092909377955, 0, 3.3237776932259474e-15, 5.0757665858737738e-16, 0.098087273756436263]
    q42: [0.098087273756436263, 0.29988262890607192, 1.8, 1.8, 1.8, 0.5861431858840519]
properties:
  dtheta_plus: 0.73186357203423691
  step_length: 0.4499999999999999
  step_height: 0.050000000000000003
  step_duration: 1.2361956396420015
  speed: 0.36402005117112252
  max_abs_torque: 51.129334378561076
  min_normal_force_mg: 0.80469627852357961
  max_friction_ratio: 0.40206873839845969
  swing_clearance_mid: 0.22249994508261867
  cost_of_transport: 0.31397383917833982
  torque_cost: 1724.2952502159644
  zero_dynamics_eigenvalue: 0.54305639246908999
  impact_friction_ratio: 0.25215697170498896
  liftoff_velocity: 0.31409653965447176
provenance:
  command: rcbf gait library --clearance-floor 0.06 --descent-rate 0.1 --friction 0.5 --torso-max 0.6 --step-first 0.3 --step-spacing 0.05 --step-count 8 --max-seconds 60 --height-min -0.2 --height-max 0.2 --height-spacing 0.05 --out /tmp/heights_t6 (step 0.45 m, height 0.05 m, degree 5, started from rabbit_0.45.yaml)
  rcbf_version: 0.1.0
  git: e2a947f-dirty
  date: 2026-12-22T08:27:48Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 1724.29
  max_constraint_violation: 2.56853e-06
  feasible: true
  evaluations: 1260
  seconds: 0.349274
  nlopt_status: 3
  settings.step_length: 0.45
  settings.step_height: 0.05
  settings.stone_width: 0.05
  settings.corner_clearance: 0.02
  settings.speed: free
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
  constraint.periodicity: -2.56853e-06
  constraint.eigenvalue: -0.356944
  constraint.phase_velocity: -0.942051
  constraint.torque_q31: -0.884725
  constraint.torque_q32: -0.939349
  constraint.torque_q41: -0.915047
  constraint.torque_q42: -0.977479
  constraint.normal_force: -0.604695
  constraint.friction+: -0.0788044
  constraint.friction-: -0.38266
  constraint.torso: -0.321507
  constraint.clearance: -2.78027e-10
  constraint.corner_current_back: -4.31878
  constraint.corner_target_near: -0.0451656
  constraint.clearance_mid: -3.45
  constraint.swing_descent: -11.4777
  constraint.impact_friction+: -0.729328
  constraint.impact_friction-: -0.240321
  constraint.liftoff: -0.282969
