format: rcbf-gait-1
model:
  file: models/rabbit.yaml
  load_mass: 10
  load_position: 0.23999999999999999
  rotor_inertia: false
  femur_length: 0.40000000000000002
  tibia_length: 0.40000000000000002
phase:
  theta_plus: -0.50847834597353692
  theta_minus: 0.42458982424397396
bezier:
  degree: 5
  coefficients:
    q31: [-1.4001452466712365, -2.0327933571472592, -0.9908355704983185, 0.97653744942170884, -0.17803169329988508, 0.05467107164482593]
    q32: [0.05467107164482593, 0.22681939621881173, 0.8061863456771885, -1.5, -1.5, -1.4001452466712365]
    q41: [1.2, 1.5450796064145087, 0.059381476390782596, 0, 1.3960468657218679, 0.15650370380289647]
    q42: [0.15650370380289647, -1.1381554723364293, 1.8, 1.7375181908329989, 1.8, 1.2]
properties:
  dtheta_plus: 0.92590918772080677
  step_length: 0.65000000000000002
  step_height: 0.14999999999999999
  step_duration: 1.3925480067303506
  speed: 0.4667702634727654
  max_abs_torque: 150.00000325847435
  min_normal_force_mg: 0.28064356026328724
  max_friction_ratio: 0.50000013155888945
  swing_clearance_mid: 0.14530709779329209
  cost_of_transport: 0.81724545875097043
  torque_cost: 10741.4888361622
  zero_dynamics_eigenvalue: 0.48347312875885667
  impact_friction_ratio: 0.038038100363193258
  liftoff_velocity: 0.056465400968941371
provenance:
  command: rcbf gait library --clearance-floor 0.06 --descent-rate 0.1 --friction 0.5 --torso-max 0.6 --step-first 0.3 --step-spacing 0.05 --step-count 8 --max-seconds 60 --height-min -0.2 --height-max 0.2 --height-spacing 0.05 --out /tmp/heights_t6 (step 0.65 m, height 0.15 m, degree 5, started from rabbit_0.65_+0.10.yaml)
  rcbf_version: 0.1.0
  git: e2a947f-dirty
  date: 2026-12-22T08:28:01Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 10741.5
  max_constraint_violation: 4.916e-06
  feasible: true
  evaluations: 1513
  seconds: 0.411808
  nlopt_status: 3
  settings.step_length: 0.65
  settings.step_height: 0.15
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
  constraint.periodicity: -2.21172e-06
  constraint.eigenvalue: -0.416527
  constraint.phase_velocity: -2.33252
  constraint.torque_q31: -0.644278
  constraint.torque_q32: -0.78574
  constraint.torque_q41: 4.916e-06
  constraint.torque_q42: -0.940103
  constraint.normal_force: -0.0806417
  constraint.friction+: -0.280644
  constraint.friction-: 2.04102e-06
  constraint.torso: -5.07586e-11
  constraint.clearance: 7.81708e-12
  constraint.corner_current_back: -2.81142
  constraint.corner_target_near: -1.9204
  constraint.clearance_mid: -1.90614
  constraint.swing_descent: -13.1703
  constraint.impact_friction+: -0.461628
  constraint.impact_friction-: -0.537649
  constraint.liftoff: -0.0576659
