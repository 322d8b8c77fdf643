format: rcbf-gait-1
model:
  file: models/rabbit.yaml
  load_mass: 0
  rotor_inertia: false
  femur_length: 0.40000000000000002
  tibia_length: 0.40000000000000002
phase:
  theta_plus: -0.5959862024935072
  theta_minus: 0.0024562985963857142
bezier:
  degree: 5
  coefficients:
    q31: [-1.4248924352234558, -2.5562744621189397, -1.0781389368391594, 0.62089581083882917, 0.21510918375413024, -0.52650166696743961]
    q32: [-0.52650166696743961, -1.8101717612689927, -0.35957336453248373, -1.1983438443642209, -1.4999999998004498, -1.4248924352234558]
    q41: [0.96237891720904456, 1.1961005261698996, 1.8313089953714886e-10, 0.36756643783471848, 0, 0.36248238287679807]
    q42: [0.36248238287679807, 0.89760596024985806, 1.8, 1.8, 1.8, 0.96237891720904456]
properties:
  dtheta_plus: 0.52271960059585698
  step_length: 0.40000000000000002
  step_height: 0.20000000000000001
  step_duration: 80790.263323001811
  speed: 4.9510916730248601e-06
  max_abs_torque: 390562159.8079766
  min_normal_force_mg: -1347000.797993181
  max_friction_ratio: 51.69460249200592
  swing_clearance_mid: 0.20103202014677146
  cost_of_transport: 450988.01991511579
  torque_cost: 224526697368161.34
  zero_dynamics_eigenvalue: 1034835.807829647
  impact_friction_ratio: 0.094514274760694406
  liftoff_velocity: 0.22118333143751701
provenance:
  command: rcbf gait library --clearance-floor 0.06 --descent-rate 0.1 --step-first 0.3 --step-spacing 0.05 --step-count 8 --max-seconds 60 --height-min -0.2 --height-max 0.2 --height-spacing 0.05 --out gaits/heights (step 0.4 m, height 0.2 m, degree 5, started from rabbit_0.40_+0.10.yaml)
  rcbf_version: 0.1.0
  git: 90ac1b8-dirty
  date: 2026-12-22T07:15:51Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 3.14282e+17
  max_constraint_violation: 1.12944e+19
  feasible: false
  evaluations: 544
  seconds: 0.11379
  nlopt_status: "stopped: nlopt roundoff-limited"
  settings.step_length: 0.4
  settings.step_height: 0.2
  settings.stone_width: 0.05
  settings.corner_clearance: 0.02
  settings.speed: free
  settings.degree: 5
  settings.torque_limit: 150
  settings.min_normal_fraction: 0.2
  settings.friction: 0.6
  settings.clearance_mid: 0.05
  settings.clearance_floor: 0.06
  settings.max_eigenvalue: 0.9
  settings.samples: 26
  settings.steps: 100
  settings.final_steps: 400
  settings.final_samples: 201
  constraint.periodicity: -724493
  constraint.eigenvalue: 1.03483e+06
  constraint.phase_velocity: 3.67747e+09
  constraint.torque_q31: 1.12944e+19
  constraint.torque_q32: 3.58981e+18
  constraint.torque_q41: 2.18064e+18
  constraint.torque_q42: 1.48689e+17
  constraint.normal_force: 2.51989e+06
  constraint.friction+: 5.16416e+08
  constraint.friction-: 2.81762e+06
  constraint.clearance: 0.199749
  constraint.corner_current_back: -4.55666
  constraint.corner_target_near: -2.48763
  constraint.clearance_mid: -3.02064
  constraint.swing_descent: -23.1122
  constraint.impact_friction+: -0.691433
  constraint.impact_friction-: -0.503243
  constraint.liftoff: -0.276095
