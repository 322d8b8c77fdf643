format: rcbf-gait-1
model:
  file: models/rabbit.yaml
  load_mass: 10
  load_position: 0.23999999999999999
  rotor_inertia: false
  femur_length: 0.40000000000000002
  tibia_length: 0.40000000000000002
phase:
  theta_plus: -0.2683637899567054
  theta_minus: 0.58018482350655121
bezier:
  degree: 5
  coefficients:
    q31: [-0.36908192252397209, -0.20496591829763514, 0.03821982534632283, 0.13923516850705314, 0.3134347402989518, 0.54564863872723524]
    q32: [0.54564863872723524, 0.46881359876342876, -0.0039396340291619871, -0.80693656204789554, -0.80234691606344521, -0.36908192252397209]
    q41: [0.15512493635723973, 0.022802687195170313, 5.7088485397722944e-16, 0, 1.5860761182280212e-14, 0.022761040781338397]
    q42: [0.022761040781338397, 0.27766942849383014, 1.7999999999998246, 1.8, 1.3303156282244595, 0.15512493635723973]
properties:
  dtheta_plus: 1.1406951574828499
  step_length: 0.65000000000000002
  step_height: -0.10000000000000001
  step_duration: 0.83135177002773941
  speed: 0.78185916411570489
  max_abs_torque: 24.313370525455134
  min_normal_force_mg: 0.41686901537798232
  max_friction_ratio: 0.50001894258860669
  swing_clearance_mid: 0.23903124015679911
  cost_of_transport: 0.16563514306953595
  torque_cost: 154.4034676094696
  zero_dynamics_eigenvalue: 0.37390431525432166
  impact_friction_ratio: 0.38465966332675944
  liftoff_velocity: 0.63503434897293898
provenance:
  command: rcbf gait library --clearance-floor 0.06 --descent-rate 0.1 --friction 0.5 --step-first 0.3 --step-spacing 0.05 --step-count 8 --max-seconds 60 --height-min -0.2 --height-max 0.2 --height-spacing 0.05 --out /tmp/heights_m10f (step 0.65 m, height -0.1 m, degree 5, started from rabbit_0.65_-0.05.yaml)
  rcbf_version: 0.1.0
  git: 1920049-dirty
  date: 2026-12-22T08:05:45Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 154.404
  max_constraint_violation: 7.94494e-06
  feasible: true
  evaluations: 631
  seconds: 0.130563
  nlopt_status: 3
  settings.step_length: 0.65
  settings.step_height: -0.1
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
  constraint.periodicity: 8.24062e-07
  constraint.eigenvalue: -0.526096
  constraint.phase_velocity: -10.7861
  constraint.torque_q31: -0.98651
  constraint.torque_q32: -0.992234
  constraint.torque_q41: -0.998573
  constraint.torque_q42: -0.973727
  constraint.normal_force: -0.216869
  constraint.friction+: 7.94494e-06
  constraint.friction-: -0.353577
  constraint.clearance: 1.17671e-06
  constraint.corner_previous_front: -0.489958
  constraint.corner_current_front: -3.40699
  constraint.clearance_mid: -3.78062
  constraint.swing_descent: -2.61574
  constraint.impact_friction+: -0.825681
  constraint.impact_friction-: -0.107651
  constraint.liftoff: -0.268004
