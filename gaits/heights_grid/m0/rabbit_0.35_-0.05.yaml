format: rcbf-gait-1
model:
  file: models/rabbit.yaml
  load_mass: 0
  rotor_inertia: false
  femur_length: 0.40000000000000002
  tibia_length: 0.40000000000000002
phase:
  theta_plus: -0.14148974657466087
  theta_minus: 0.31084366296681287
bezier:
  degree: 5
  coefficients:
    q31: [-0.1445327954481459, 0.065382218082552568, 0.12968587781113797, 0.13071675411026673, 0.18176625437933489, 0.14617004130821054]
    q32: [0.14617004130821054, 0.033715349686682189, -0.33699227482205746, -0.76527548246503341, -0.39406259013821315, -0.1445327954481459]
    q41: [0.16102922491282329, -0.04890320984040708, 0, 1.1332043519731458e-17, 0.1841484113502132, 0.4842903704830579]
    q42: [0.4842903704830579, 0.88264265957687216, 1.8, 1.8, 0.87042963791454897, 0.16102922491282329]
properties:
  dtheta_plus: 0.88918677333237517
  step_length: 0.34999999999999998
  step_height: -0.050000000000000003
  step_duration: 0.58393875224670966
  speed: 0.59937792902658338
  max_abs_torque: 11.175812276235817
  min_normal_force_mg: 0.19999372776723043
  max_friction_ratio: 0.50004658517277101
  swing_clearance_mid: 0.20932817483118768
  cost_of_transport: 0.11549389222499315
  torque_cost: 49.760718698938049
  zero_dynamics_eigenvalue: 0.46594231169444933
  impact_friction_ratio: 0.27214417510254962
  liftoff_velocity: 0.6919171600871864
provenance:
  command: rcbf gait library --clearance-floor 0.06 --descent-rate 0.1 --speed-min 0.3 --friction 0.5 --torso-max 0.6 --reach-r1 0.5 --step-first 0.3 --step-spacing 0.05 --step-count 8 --max-seconds 60 --height-min -0.2 --height-max 0.2 --height-spacing 0.05 --out gaits/heights_grid --loads 0,5,10,15,20 (load 0 kg) (step 0.35 m, height -0.05 m, degree 5, started from rabbit_0.35.yaml)
  rcbf_version: 0.1.0
  git: 1323ce1-dirty
  date: 2026-12-22T11:14:57Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 49.7607
  max_constraint_violation: 9.26208e-06
  feasible: true
  evaluations: 901
  seconds: 0.144352
  nlopt_status: 3
  settings.step_length: 0.35
  settings.step_height: -0.05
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
  constraint.periodicity: 5.53699e-07
  constraint.eigenvalue: -0.434058
  constraint.phase_velocity: -7.41517
  constraint.torque_q31: -0.999435
  constraint.torque_q32: -0.994449
  constraint.torque_q41: -0.999276
  constraint.torque_q42: -0.997544
  constraint.normal_force: 6.00434e-06
  constraint.friction+: 9.26208e-06
  constraint.friction-: -0.200003
  constraint.torso: -0.861841
  constraint.reach: -0.4
  constraint.clearance: -5.15381e-08
  constraint.corner_previous_front: -0.570703
  constraint.corner_current_front: -2.77026
  constraint.clearance_mid: -3.18656
  constraint.swing_descent: -5.297
  constraint.impact_friction+: -0.745047
  constraint.impact_friction-: -0.21986
  constraint.liftoff: -0.472522
  constraint.speed_min: -0.997925
