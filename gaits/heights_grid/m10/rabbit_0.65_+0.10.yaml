format: rcbf-gait-1
model:
  file: models/rabbit.yaml
  load_mass: 10
  load_position: 0.23999999999999999
  rotor_inertia: false
  femur_length: 0.40000000000000002
  tibia_length: 0.40000000000000002
phase:
  theta_plus: -0.48916686663914122
  theta_minus: 0.40391066958881372
bezier:
  degree: 5
  coefficients:
    q31: [-1.3587590916671142, -1.7023745171619686, -1.0251569282802773, 0.40338426607688066, -0.57831816689969961, -0.094164312475107759]
    q32: [-0.094164312475107759, 0.35983797967750453, 0.28932107629223958, -1.4999999999999989, -1.5, -1.3587590916671142]
    q41: [0.92021765056226901, 1.3195090031393988, 0, 6.6932522316211131e-16, 1.2429384184843544, 0.17718316463416614]
    q42: [0.17718316463416614, -1.0327161905650784, 1.8, 1.8, 1.5712914754066118, 0.92021765056226901]
properties:
  dtheta_plus: 1.1325132802354512
  step_length: 0.64999999999999991
  step_height: 0.10000000000000001
  step_duration: 1.209027681399524
  speed: 0.53762209914630321
  max_abs_torque: 130.67492337142556
  min_normal_force_mg: 0.20000002352985258
  max_friction_ratio: 0.47781075147749652
  swing_clearance_mid: 0.17092878540132489
  cost_of_transport: 0.56802107906434607
  torque_cost: 5796.0211389332244
  zero_dynamics_eigenvalue: 0.55639550265368531
  impact_friction_ratio: 0.37211218896740911
  liftoff_velocity: 0.075690467108292497
provenance:
  command: rcbf gait library --clearance-floor 0.06 --descent-rate 0.1 --speed-min 0.3 --friction 0.5 --torso-max 0.6 --reach-r1 0.5 --step-first 0.3 --step-spacing 0.05 --step-count 8 --max-seconds 60 --height-min -0.2 --height-max 0.2 --height-spacing 0.05 --out gaits/heights_grid --loads 0,5,10,15,20 (load 10 kg) (step 0.65 m, height 0.1 m, degree 5, started from rabbit_0.65_+0.05.yaml)
  rcbf_version: 0.1.0
  git: 1323ce1-dirty
  date: 2026-12-22T11:14:08Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 5796.02
  max_constraint_violation: 2.1772e-06
  feasible: true
  evaluations: 1283
  seconds: 0.215002
  nlopt_status: 3
  settings.step_length: 0.65
  settings.step_height: 0.1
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
  constraint.periodicity: -1.7784e-06
  constraint.eigenvalue: -0.343604
  constraint.phase_velocity: -3.89035
  constraint.torque_q31: -0.726973
  constraint.torque_q32: -0.799496
  constraint.torque_q41: -0.241066
  constraint.torque_q42: -0.907816
  constraint.normal_force: 2.1772e-06
  constraint.friction+: -0.176086
  constraint.friction-: -0.0239115
  constraint.torso: -1.04379e-09
  constraint.reach: -0.4
  constraint.clearance: 6.01627e-10
  constraint.corner_current_back: -3.0959
  constraint.corner_target_near: -4.13719e-09
  constraint.clearance_mid: -2.41858
  constraint.swing_descent: -6.71686
  constraint.impact_friction+: -0.817357
  constraint.impact_friction-: -0.119859
  constraint.liftoff: -0.0577496
  constraint.speed_min: -0.792104
