format: rcbf-gait-1
model:
  file: models/rabbit.yaml
  load_mass: 10
  load_position: 0.23999999999999999
  rotor_inertia: false
  femur_length: 0.40000000000000002
  tibia_length: 0.40000000000000002
phase:
  theta_plus: -0.10589515527042166
  theta_minus: 0.55191711503441898
bezier:
  degree: 5
  coefficients:
    q31: [-0.046296775167652654, 0.17404869495287847, 0.0043640672249002635, 0.3276595624277584, 0.18273240040754388, 0.16519203084736875]
    q32: [0.16519203084736875, 0.038383025462695508, -0.71668348767937162, -0.35736058473154841, -0.32552994347365122, -0.046296775167652654]
    q41: [0.13176698736592676, -0.16215937987784654, 6.4074859104763758e-18, 0.2889954902753919, 0.74368324271605457, 1.024413915945565]
    q42: [1.024413915945565, 1.3659652334492216, 1.8, 1.8, 1.1500453702224238, 0.13176698736592676]
properties:
  dtheta_plus: 0.75279131327694326
  step_length: 0.4499999999999999
  step_height: -0.20000000000000001
  step_duration: 0.67743323491519902
  speed: 0.66427210359162669
  max_abs_torque: 33.753166361335623
  min_normal_force_mg: 0.19907693140238769
  max_friction_ratio: 0.27300937199248182
  swing_clearance_mid: 0.24011201939001631
  cost_of_transport: 0.31728321270345894
  torque_cost: 269.77466217976479
  zero_dynamics_eigenvalue: 0.22863816223101133
  impact_friction_ratio: 0.17688981747763385
  liftoff_velocity: 0.64750028508281421
provenance:
  command: rcbf gait library --clearance-floor 0.06 --descent-rate 0.1 --friction 0.5 --step-first 0.3 --step-spacing 0.05 --step-count 8 --max-seconds 60 --height-min -0.2 --height-max 0.2 --height-spacing 0.05 --out /tmp/heights_m10f (step 0.45 m, height -0.2 m, degree 5, started from rabbit_0.45_-0.15.yaml)
  rcbf_version: 0.1.0
  git: 1920049-dirty
  date: 2026-12-22T08:05:32Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 269.775
  max_constraint_violation: 2.53319e-06
  feasible: true
  evaluations: 683
  seconds: 0.188065
  nlopt_status: 3
  settings.step_length: 0.45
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
  constraint.periodicity: 5.43048e-07
  constraint.eigenvalue: -0.671362
  constraint.phase_velocity: -7.4011
  constraint.torque_q31: -0.993786
  constraint.torque_q32: -0.993088
  constraint.torque_q41: -0.98967
  constraint.torque_q42: -0.949366
  constraint.normal_force: 2.53319e-06
  constraint.friction+: -0.0942043
  constraint.friction-: -0.0751655
  constraint.clearance: 3.28765e-07
  constraint.corner_previous_front: -0.0611455
  constraint.corner_current_front: -3.81485
  constraint.clearance_mid: -3.80224
  constraint.swing_descent: -6.82672
  constraint.impact_friction+: -0.666542
  constraint.impact_friction-: -0.318171
  constraint.liftoff: -0.265491
