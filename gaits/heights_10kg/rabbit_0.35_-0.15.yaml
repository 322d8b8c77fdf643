format: rcbf-gait-1
model:
  file: models/rabbit.yaml
  load_mass: 10
  load_position: 0.23999999999999999
  rotor_inertia: false
  femur_length: 0.40000000000000002
  tibia_length: 0.40000000000000002
phase:
  theta_plus: -0.094163653411525355
  theta_minus: 0.40300091027952273
bezier:
  degree: 5
  coefficients:
    q31: [-0.054314648155345049, 0.1593529307321333, -0.047371397238980421, 0.18107779116778, 0.055656071459650742, 0.0032924802123806968]
    q32: [0.0032924802123806968, -0.11447579401214265, -0.82668671176291542, -0.52434017284909684, -0.30717518800492438, -0.054314648155345049]
    q41: [0.12627624818735367, -0.12948503139400064, 2.6782387698792926e-18, 0.25782856363875678, 0.69700615038288216, 1.0053911188339983]
    q42: [1.0053911188339983, 1.3704814480876535, 1.8, 1.8, 0.95618934262888422, 0.12627624818735367]
properties:
  dtheta_plus: 0.67529619047525336
  step_length: 0.34999999999999987
  step_height: -0.14999999999999999
  step_duration: 0.63611962198024574
  speed: 0.55021097904580729
  max_abs_torque: 15.37994809300711
  min_normal_force_mg: 0.19940473368529332
  max_friction_ratio: 0.2265255738680953
  swing_clearance_mid: 0.22563721431096398
  cost_of_transport: 0.30141938455497086
  torque_cost: 208.65884172176703
  zero_dynamics_eigenvalue: 0.27152237935646101
  impact_friction_ratio: 0.15265206835639653
  liftoff_velocity: 0.68032756624215862
provenance:
  command: rcbf gait library --clearance-floor 0.06 --descent-rate 0.1 --friction 0.5 --torso-max 0.6 --step-first 0.3 --step-spacing 0.05 --step-count 8 --max-seconds 60 --height-min -0.2 --height-max 0.2 --height-spacing 0.05 --out /tmp/heights_t6 (step 0.35 m, height -0.15 m, degree 5, started from rabbit_0.35_-0.10.yaml)
  rcbf_version: 0.1.0
  git: e2a947f-dirty
  date: 2026-12-22T08:27:42Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 208.659
  max_constraint_violation: 2.18863e-06
  feasible: true
  evaluations: 901
  seconds: 0.282224
  nlopt_status: 3
  settings.step_length: 0.35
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
  constraint.periodicity: 3.2861e-07
  constraint.eigenvalue: -0.628478
  constraint.phase_velocity: -4.71228
  constraint.torque_q31: -0.997068
  constraint.torque_q32: -0.991084
  constraint.torque_q41: -0.993365
  constraint.torque_q42: -0.989511
  constraint.normal_force: 2.18863e-06
  constraint.friction+: -0.0875509
  constraint.friction-: -0.101537
  constraint.torso: -0.828355
  constraint.clearance: -1.26133e-09
  constraint.corner_previous_front: -0.135924
  constraint.corner_current_front: -3.3951
  constraint.clearance_mid: -3.51274
  constraint.swing_descent: -8.10274
  constraint.impact_friction+: -0.645178
  constraint.impact_friction-: -0.34337
  constraint.liftoff: -0.362363
