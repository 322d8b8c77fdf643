format: rcbf-gait-1
model:
  file: models/rabbit.yaml
  load_mass: 10
  load_position: 0.23999999999999999
  rotor_inertia: false
  femur_length: 0.40000000000000002
  tibia_length: 0.40000000000000002
phase:
  theta_plus: -0.50271755586151512
  theta_minus: 0.34453548987847138
bezier:
  degree: 5
  coefficients:
    q31: [-1.1826319282910007, -1.2222894844322112, -0.59047220811727008, -0.35255375103221787, -0.96169124518754134, -0.35106164041293542]
    q32: [-0.35106164041293542, 0.20822161002111028, -0.1961116253529874, -1.4539313398907501, -1.5, -1.1826319282910007]
    q41: [0.24947853831968211, 0.77729543195793416, 4.6586812098986519e-21, 0, 0.84067510464824013, 0.28084405404352436]
    q42: [0.28084405404352436, -0.44952114709199859, 1.7452883590693435, 1.255289337996949, 0.2568300575961972, 0.24947853831968211]
properties:
  dtheta_plus: 1.6385236674506856
  step_length: 0.65000000000000013
  step_height: 0.050000000000000003
  step_duration: 0.96073678227276849
  speed: 0.67656408289305481
  max_abs_torque: 116.90868894743484
  min_normal_force_mg: 0.87615249952656893
  max_friction_ratio: 0.49999494313090859
  swing_clearance_mid: 0.084105207476312394
  cost_of_transport: 0.35158968590947398
  torque_cost: 2423.1556498004916
  zero_dynamics_eigenvalue: 0.78310697972075438
  impact_friction_ratio: 0.41834587876921653
  liftoff_velocity: 0.39232095528088473
provenance:
  command: rcbf gait library --clearance-floor 0.06 --descent-rate 0.1 --friction 0.5 --torso-max 0.6 --step-first 0.3 --step-spacing 0.05 --step-count 8 --max-seconds 60 --height-min -0.2 --height-max 0.2 --height-spacing 0.05 --out /tmp/heights_t6 (step 0.65 m, height 0.05 m, degree 5, started from rabbit_0.65.yaml)
  rcbf_version: 0.1.0
  git: e2a947f-dirty
  date: 2026-12-22T08:28:00Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 2423.15
  max_constraint_violation: 1.87687e-06
  feasible: true
  evaluations: 3793
  seconds: 1.03998
  nlopt_status: 3
  settings.step_length: 0.65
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
  constraint.periodicity: -1.87687e-06
  constraint.eigenvalue: -0.116893
  constraint.phase_velocity: -5.7362
  constraint.torque_q31: -0.392543
  constraint.torque_q32: -0.917476
  constraint.torque_q41: -0.915879
  constraint.torque_q42: -0.932717
  constraint.normal_force: -0.67615
  constraint.friction+: -0.125427
  constraint.friction-: -3.14496e-06
  constraint.torso: -0.0131667
  constraint.clearance: -2.44502e-07
  constraint.corner_current_back: -1.08846
  constraint.corner_target_near: -3.6152e-06
  constraint.clearance_mid: -0.682104
  constraint.swing_descent: -3.39382
  constraint.impact_friction+: -0.847198
  constraint.impact_friction-: -0.075328
  constraint.liftoff: -0.175441
