format: rcbf-gait-1
model:
  file: models/rabbit.yaml
  load_mass: 10
  load_position: 0.23999999999999999
  rotor_inertia: false
  femur_length: 0.40000000000000002
  tibia_length: 0.40000000000000002
phase:
  theta_plus: -0.16358329451678388
  theta_minus: 0.35118534791410355
bezier:
  degree: 5
  coefficients:
    q31: [-0.18128791099533548, 0.043586622408607084, 0.097326553124755188, 0.070325099690332876, 0.21208214332444539, 0.21406739560424115]
    q32: [0.21406739560424115, 0.099749919387900496, -0.31623065696552521, -0.86296575015143429, -0.49354600653929709, -0.18128791099533548]
    q41: [0.14814292634511508, -0.060998929880602709, 3.6003135423044036e-18, 7.7445810554236782e-18, 0.096820985724032416, 0.38696959800773661]
    q42: [0.38696959800773661, 0.81531699503412014, 1.8, 1.8, 0.984718076109665, 0.14814292634511508]
properties:
  dtheta_plus: 0.98409766752947048
  step_length: 0.39999999999999991
  step_height: -0.050000000000000003
  step_duration: 0.60864474763154142
  speed: 0.6571978178675586
  max_abs_torque: 10.938091027809179
  min_normal_force_mg: 0.20000036562401238
  max_friction_ratio: 0.50004143989625249
  swing_clearance_mid: 0.21275831847530552
  cost_of_transport: 0.13275389651383659
  torque_cost: 61.71142203621509
  zero_dynamics_eigenvalue: 0.48406860121532813
  impact_friction_ratio: 0.27323387625468037
  liftoff_velocity: 0.69492945872830814
provenance:
  command: rcbf gait library --clearance-floor 0.06 --descent-rate 0.1 --friction 0.5 --step-first 0.3 --step-spacing 0.05 --step-count 8 --max-seconds 60 --height-min -0.2 --height-max 0.2 --height-spacing 0.05 --out /tmp/heights_m10f (step 0.4 m, height -0.05 m, degree 5, started from rabbit_0.40.yaml)
  rcbf_version: 0.1.0
  git: 1920049-dirty
  date: 2026-12-22T08:05:29Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 61.7114
  max_constraint_violation: 8.23236e-06
  feasible: true
  evaluations: 816
  seconds: 0.148859
  nlopt_status: 3
  settings.step_length: 0.4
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
  constraint.periodicity: 4.16233e-07
  constraint.eigenvalue: -0.415931
  constraint.phase_velocity: -8.72271
  constraint.torque_q31: -0.998477
  constraint.torque_q32: -0.994683
  constraint.torque_q41: -0.999155
  constraint.torque_q42: -0.995696
  constraint.normal_force: -6.81466e-07
  constraint.friction+: 8.23236e-06
  constraint.friction-: -0.200009
  constraint.clearance: 7.16313e-07
  constraint.corner_previous_front: -0.501026
  constraint.corner_current_front: -3.01567
  constraint.clearance_mid: -3.25517
  constraint.swing_descent: -4.21454
  constraint.impact_friction+: -0.745892
  constraint.impact_friction-: -0.218748
  constraint.liftoff: -0.42549
