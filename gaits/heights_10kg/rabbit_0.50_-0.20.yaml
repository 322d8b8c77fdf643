format: rcbf-gait-1
model:
  file: models/rabbit.yaml
  load_mass: 10
  load_position: 0.23999999999999999
  rotor_inertia: false
  femur_length: 0.40000000000000002
  tibia_length: 0.40000000000000002
phase:
  theta_plus: -0.11652502977648505
  theta_minus: 0.60188194894818214
bezier:
  degree: 5
  coefficients:
    q31: [-0.069729957306345514, 0.16511527280072857, 0.0094339996318533736, 0.31496039228435457, 0.23791177623662629, 0.26211288858314924]
    q32: [0.26211288858314924, 0.16975863368836, -0.65963450962885695, -0.42832341780432914, -0.37940229031461215, -0.069729957306345514]
    q41: [0.13359386951184971, -0.12577927069216671, 2.8339120506382924e-17, 0.25955878597951654, 0.65556922487956248, 0.90672213518219447]
    q42: [0.90672213518219447, 1.2198625056928385, 1.8, 1.8, 1.1998836495197105, 0.13359386951184971]
properties:
  dtheta_plus: 0.91090145155874747
  step_length: 0.49999999999999983
  step_height: -0.20000000000000001
  step_duration: 0.64208020085409057
  speed: 0.7787189191239714
  max_abs_torque: 36.610483865194503
  min_normal_force_mg: 0.19895683394648009
  max_friction_ratio: 0.30765774428216452
  swing_clearance_mid: 0.23729892580153275
  cost_of_transport: 0.28253460663439767
  torque_cost: 233.71070887623338
  zero_dynamics_eigenvalue: 0.24489618037142419
  impact_friction_ratio: 0.19491818497285815
  liftoff_velocity: 0.68004506641947482
provenance:
  command: rcbf gait library --clearance-floor 0.06 --descent-rate 0.1 --friction 0.5 --torso-max 0.6 --step-first 0.3 --step-spacing 0.05 --step-count 8 --max-seconds 60 --height-min -0.2 --height-max 0.2 --height-spacing 0.05 --out /tmp/heights_t6 (step 0.5 m, height -0.2 m, degree 5, started from rabbit_0.50_-0.15.yaml)
  rcbf_version: 0.1.0
  git: e2a947f-dirty
  date: 2026-12-22T08:27:54Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 233.71
  max_constraint_violation: 9.29737e-06
  feasible: true
  evaluations: 732
  seconds: 0.284367
  nlopt_status: 3
  settings.step_length: 0.5
  settings.step_height: -0.2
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
  constraint.periodicity: -9.29737e-06
  constraint.eigenvalue: -0.655104
  constraint.phase_velocity: -11.2669
  constraint.torque_q31: -0.994361
  constraint.torque_q32: -0.98869
  constraint.torque_q41: -0.990832
  constraint.torque_q42: -0.94043
  constraint.normal_force: 9.2554e-06
  constraint.friction+: -0.080659
  constraint.friction-: -0.0940325
  constraint.torso: -0.81068
  constraint.clearance: -3.17603e-07
  constraint.corner_previous_front: -0.022401
  constraint.corner_current_front: -3.86883
  constraint.clearance_mid: -3.74598
  constraint.swing_descent: -6.08142
  constraint.impact_friction+: -0.682082
  constraint.impact_friction-: -0.299446
  constraint.liftoff: -0.257755
