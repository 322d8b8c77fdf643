format: rcbf-gait-1
model:
  file: models/rabbit.yaml
  load_mass: 10
  load_position: 0.23999999999999999
  rotor_inertia: false
  femur_length: 0.40000000000000002
  tibia_length: 0.40000000000000002
phase:
  theta_plus: -0.15144667821332225
  theta_minus: 0.5916861069997581
bezier:
  degree: 5
  coefficients:
    q31: [-0.1215901660084294, 0.098612436286088789, 0.09748068016984153, 0.32370819574579529, 0.34686094246377291, 0.41161155765221014]
    q32: [0.41161155765221014, 0.30376570449819734, -0.32014669658367734, -0.59715880253329545, -0.44826274518422082, -0.1215901660084294]
    q41: [0.12830694124844985, -0.045656211085985554, 1.4645404798818766e-17, 1.3069393128716998e-16, 0.31728189260478473, 0.54816906435333146]
    q42: [0.54816906435333146, 0.93720307528524194, 1.8, 1.8, 1.1757941408133228, 0.12830694124844985]
properties:
  dtheta_plus: 1.1452875031798344
  step_length: 0.54999999999999993
  step_height: -0.14999999999999999
  step_duration: 0.59968489092928678
  speed: 0.91714833626657843
  max_abs_torque: 30.033854332799812
  min_normal_force_mg: 0.19819850327323227
  max_friction_ratio: 0.3810548438065382
  swing_clearance_mid: 0.23900383902176475
  cost_of_transport: 0.18700227480007101
  torque_cost: 119.22101043380765
  zero_dynamics_eigenvalue: 0.32088137327681227
  impact_friction_ratio: 0.25319109594720063
  liftoff_velocity: 0.77919583948843962
provenance:
  command: rcbf gait library --clearance-floor 0.06 --descent-rate 0.1 --friction 0.5 --torso-max 0.6 --step-first 0.3 --step-spacing 0.05 --step-count 8 --max-seconds 60 --height-min -0.2 --height-max 0.2 --height-spacing 0.05 --out /tmp/heights_t6 (step 0.55 m, height -0.15 m, degree 5, started from rabbit_0.55_-0.10.yaml)
  rcbf_version: 0.1.0
  git: e2a947f-dirty
  date: 2026-12-22T08:27:57Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 119.221
  max_constraint_violation: 9.60155e-06
  feasible: true
  evaluations: 563
  seconds: 0.16958
  nlopt_status: 3
  settings.step_length: 0.55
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
  constraint.periodicity: -9.60155e-06
  constraint.eigenvalue: -0.579119
  constraint.phase_velocity: -18.4774
  constraint.torque_q31: -0.997411
  constraint.torque_q32: -0.995318
  constraint.torque_q41: -0.994419
  constraint.torque_q42: -0.959909
  constraint.normal_force: 6.5596e-06
  constraint.friction+: -0.0335054
  constraint.friction-: -0.142332
  constraint.torso: -0.843317
  constraint.clearance: -4.69647e-07
  constraint.corner_previous_front: -0.106335
  constraint.corner_current_front: -3.61676
  constraint.clearance_mid: -3.78008
  constraint.swing_descent: -4.62525
  constraint.impact_friction+: -0.730151
  constraint.impact_friction-: -0.239259
  constraint.liftoff: -0.309582
