format: rcbf-gait-1
model:
  file: models/rabbit.yaml
  load_mass: 10
  load_position: 0.23999999999999999
  rotor_inertia: false
  femur_length: 0.40000000000000002
  tibia_length: 0.40000000000000002
phase:
  theta_plus: -0.10876273092050061
  theta_minus: 0.45303389957057638
bezier:
  degree: 5
  coefficients:
    q31: [-0.071512093866227394, 0.14854488788740328, -0.038129887241131581, 0.21575989715369207, 0.11596381920244066, 0.091209432863182366]
    q32: [0.091209432863182366, -0.016674036689148283, -0.7724761933893175, -0.54003096753982038, -0.34240006193994915, -0.071512093866227394]
    q41: [0.12725736059350026, -0.11441645631081165, 0, 0.20657766741155481, 0.63219919677224856, 0.92540756811683467]
    q42: [0.92540756811683467, 1.2863099602630632, 1.8, 1.8, 1.0045050993350098, 0.12725736059350026]
properties:
  dtheta_plus: 0.78068903883133933
  step_length: 0.39999999999999997
  step_height: -0.14999999999999999
  step_duration: 0.635760869753493
  speed: 0.62916737885282892
  max_abs_torque: 19.347565407755873
  min_normal_force_mg: 0.19785671116881476
  max_friction_ratio: 0.25144979715940774
  swing_clearance_mid: 0.22630112532068503
  cost_of_transport: 0.26537101244586286
  torque_cost: 187.75858694469898
  zero_dynamics_eigenvalue: 0.27899516127154267
  impact_friction_ratio: 0.17646174576476448
  liftoff_velocity: 0.69926849838734695
provenance:
  command: rcbf gait library --clearance-floor 0.06 --descent-rate 0.1 --friction 0.5 --torso-max 0.6 --step-first 0.3 --step-spacing 0.05 --step-count 8 --max-seconds 60 --height-min -0.2 --height-max 0.2 --height-spacing 0.05 --out /tmp/heights_t6 (step 0.4 m, height -0.15 m, degree 5, started from rabbit_0.40_-0.10.yaml)
  rcbf_version: 0.1.0
  git: e2a947f-dirty
  date: 2026-12-22T08:27:47Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 187.759
  max_constraint_violation: 1.81003e-06
  feasible: true
  evaluations: 750
  seconds: 0.187936
  nlopt_status: 3
  settings.step_length: 0.4
  settings.step_height: -0.15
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
  constraint.periodicity: 2.94306e-07
  constraint.eigenvalue: -0.621005
  constraint.phase_velocity: -6.68111
  constraint.torque_q31: -0.997082
  constraint.torque_q32: -0.988455
  constraint.torque_q41: -0.98911
  constraint.torque_q42: -0.983363
  constraint.normal_force: 1.81003e-06
  constraint.friction+: -0.0830497
  constraint.friction-: -0.11048
  constraint.torso: -0.831868
  constraint.clearance: -1.34464e-09
  constraint.corner_previous_front: -0.100683
  constraint.corner_current_front: -3.5378
  constraint.clearance_mid: -3.52602
  constraint.swing_descent: -6.92977
  constraint.impact_friction+: -0.666169
  constraint.impact_friction-: -0.318616
  constraint.liftoff: -0.337363
