format: rcbf-gait-1
model:
  file: models/rabbit.yaml
  load_mass: 10
  load_position: 0.23999999999999999
  rotor_inertia: false
  femur_length: 0.40000000000000002
  tibia_length: 0.40000000000000002
phase:
  theta_plus: -0.14212738864986624
  theta_minus: 0.30994989247820154
bezier:
  degree: 5
  coefficients:
    q31: [-0.16436296296043648, 0.050557679506546133, 0.085464157203619745, 0.056093770113661325, 0.1410059950664117, 0.11855579875108835]
    q32: [0.11855579875108835, -0.0010506638533059193, -0.39813027749049856, -0.86194254344849985, -0.45258273834986129, -0.16436296296043648]
    q41: [0.14320112807184043, -0.068652183040679216, 0, 1.3143833759018606e-18, 0.1782627963107607, 0.48151816690492633]
    q42: [0.48151816690492633, 0.90342671937069197, 1.7999999999999998, 1.8, 0.90585504803155747, 0.14320112807184043]
properties:
  dtheta_plus: 0.8788866037186045
  step_length: 0.34999999999999987
  step_height: -0.050000000000000003
  step_duration: 0.58907842439984581
  speed: 0.59414839434423439
  max_abs_torque: 14.079334881185977
  min_normal_force_mg: 0.19999845354387574
  max_friction_ratio: 0.42747801377396977
  swing_clearance_mid: 0.20963805371654143
  cost_of_transport: 0.13981869964464627
  torque_cost: 62.261351821378284
  zero_dynamics_eigenvalue: 0.47525903667054847
  impact_friction_ratio: 0.23609879798260405
  liftoff_velocity: 0.69781240926141197
provenance:
  command: rcbf gait library --clearance-floor 0.06 --descent-rate 0.1 --friction 0.5 --torso-max 0.6 --step-first 0.3 --step-spacing 0.05 --step-count 8 --max-seconds 60 --height-min -0.2 --height-max 0.2 --height-spacing 0.05 --out /tmp/heights_t6 (step 0.35 m, height -0.05 m, degree 5, started from rabbit_0.35.yaml)
  rcbf_version: 0.1.0
  git: e2a947f-dirty
  date: 2026-12-22T08:27:42Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 62.2611
  max_constraint_violation: 5.37509e-06
  feasible: true
  evaluations: 884
  seconds: 0.27723
  nlopt_status: 3
  settings.step_length: 0.35
  settings.step_height: -0.05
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
  constraint.periodicity: -5.28579e-06
  constraint.eigenvalue: -0.424741
  constraint.phase_velocity: -7.00707
  constraint.torque_q31: -0.999399
  constraint.torque_q32: -0.99119
  constraint.torque_q41: -0.998976
  constraint.torque_q42: -0.996574
  constraint.normal_force: 5.37509e-06
  constraint.friction+: -0.0145035
  constraint.friction-: -0.185491
  constraint.torso: -0.909798
  constraint.clearance: -1.44941e-08
  constraint.corner_previous_front: -0.531568
  constraint.corner_current_front: -2.8817
  constraint.clearance_mid: -3.19276
  constraint.swing_descent: -5.1571
  constraint.impact_friction+: -0.716402
  constraint.impact_friction-: -0.25684
  constraint.liftoff: -0.466684
