format: rcbf-gait-1
model:
  file: models/rabbit.yaml
  load_mass: 15
  load_position: 0.23999999999999999
  rotor_inertia: false
  femur_length: 0.40000000000000002
  tibia_length: 0.40000000000000002
phase:
  theta_plus: -0.499567374900446
  theta_minus: 0.38907470949745954
bezier:
  degree: 5
  coefficients:
    q31: [-1.3707453825140878, -1.6735527248428674, -1.0361527073956442, 0.32843820186701628, -0.66995228966124643, -0.13827365750759324]
    q32: [-0.13827365750759324, 0.37593251276116291, 0.42046414885357608, -1.4999999999999147, -1.4999999999999842, -1.3707453825140878]
    q41: [0.86736585384440235, 1.3009358981138801, 0, 1.4140511487668731e-15, 1.2388812803736273, 0.17970657262722411]
    q42: [0.17970657262722411, -1.0271943239658183, 1.7999999999999983, 1.799999999999798, 1.3221858954864438, 0.86736585384440235]
properties:
  dtheta_plus: 1.1645077193531996
  step_length: 0.65000000000000013
  step_height: 0.10000000000000001
  step_duration: 1.2028405291288358
  speed: 0.54038751127779705
  max_abs_torque: 140.19797703826629
  min_normal_force_mg: 0.20000005392564199
  max_friction_ratio: 0.49999999471124396
  swing_clearance_mid: 0.17468119704416879
  cost_of_transport: 0.61982638600983231
  torque_cost: 6901.6617578146379
  zero_dynamics_eigenvalue: 0.58495391643937122
  impact_friction_ratio: 0.35996464603586587
  liftoff_velocity: 0.068779670852780195
provenance:
  command: rcbf gait library --clearance-floor 0.06 --descent-rate 0.1 --speed-min 0.3 --friction 0.5 --torso-max 0.6 --reach-r1 0.5 --step-first 0.3 --step-spacing 0.05 --step-count 8 --max-seconds 60 --height-min -0.2 --height-max 0.2 --height-spacing 0.05 --out gaits/heights_grid --loads 0,5,10,15,20 (load 15 kg) (step 0.65 m, height 0.1 m, degree 5, started from rabbit_0.65_+0.05.yaml)
  rcbf_version: 0.1.0
  git: 1323ce1-dirty
  date: 2026-12-22T11:14:49Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 6901.66
  max_constraint_violation: 2.66636e-06
  feasible: true
  evaluations: 1587
  seconds: 0.265969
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
  constraint.periodicity: -1.68235e-06
  constraint.eigenvalue: -0.315046
  constraint.phase_velocity: -4.14108
  constraint.torque_q31: -0.655764
  constraint.torque_q32: -0.723594
  constraint.torque_q41: -0.126419
  constraint.torque_q42: -0.883663
  constraint.normal_force: 2.66636e-06
  constraint.friction+: -0.180214
  constraint.friction-: 1.18233e-06
  constraint.torso: -1.32691e-09
  constraint.reach: -0.4
  constraint.clearance: 1.22271e-09
  constraint.corner_current_back: -2.83252
  constraint.corner_target_near: 3.27108e-09
  constraint.clearance_mid: -2.49362
  constraint.swing_descent: -5.33508
  constraint.impact_friction+: -0.809139
  constraint.impact_friction-: -0.131759
  constraint.liftoff: -0.0509355
  constraint.speed_min: -0.80132
