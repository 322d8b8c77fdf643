format: rcbf-gait-1
model:
  file: models/rabbit.yaml
  load_mass: 0
  rotor_inertia: false
  femur_length: 0.40000000000000002
  tibia_length: 0.40000000000000002
phase:
  theta_plus: 0.00074174486146844076
  theta_minus: 0.46462672188112553
bezier:
  degree: 5
  coefficients:
    q31: [0.37418420611760678, 1.5653334151966301, -0.5327489297425545, 0.85916696058641007, 0.255566508176025, 0.28843176890765543]
    q32: [0.28843176890765543, 0.66209995844287817, -0.89098798732571494, 0.013148350799551567, -0.059105158237024225, 0.37418420611760678]
    q41: [0.053115077487723372, -1.2989491127009138, 0.058027602297342572, 0.014224904478797967, 0.82336785654260813, 1.1523899059469402]
    q42: [1.1523899059469402, 1.3983210455178838, 1.8, 1.8, 0.97536143331309555, 0.053115077487723372]
properties:
  dtheta_plus: 0
  step_length: 0.29999999999999993
  step_height: -0.20000000000000001
  step_duration: 463884.97701965889
  speed: 6.4671204040152891e-07
  max_abs_torque: 254.73560132859151
  min_normal_force_mg: -0.0024577360368691534
  max_friction_ratio: 43.378433928801144
  swing_clearance_mid: 0.25714401346598514
  cost_of_transport: 0.66132362670609457
  torque_cost: 1366619160.2617359
  zero_dynamics_eigenvalue: -2474.9202041662793
  impact_friction_ratio: 0.083167981340262445
  liftoff_velocity: 0
provenance:
  command: rcbf gait library --clearance-floor 0.06 --descent-rate 0.1 --speed-min 0.3 --friction 0.5 --torso-max 0.6 --step-first 0.3 --step-spacing 0.05 --step-count 8 --max-seconds 60 --height-min -0.2 --height-max 0.2 --height-spacing 0.05 --out gaits/heights_grid/m0 (step 0.3 m, height -0.2 m, degree 5, started from rabbit_0.30_-0.15.yaml)
  rcbf_version: 0.1.0
  git: 5f7d850-dirty
  date: 2026-12-22T10:31:44Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 1.15502e+09
  max_constraint_violation: 23831.8
  feasible: false
  evaluations: 9367
  seconds: 2.48202
  nlopt_status: "stopped: nlopt roundoff-limited"
  settings.step_length: 0.3
  settings.step_height: -0.2
  settings.stone_width: 0.05
  settings.corner_clearance: 0.02
  settings.speed: free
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
  constraint.periodicity: -3692.98
  constraint.eigenvalue: -2475.82
  constraint.phase_velocity: 23831.8
  constraint.torque_q31: -0.0208733
  constraint.torque_q32: -0.970426
  constraint.torque_q41: -0.982657
  constraint.torque_q42: -0.987132
  constraint.normal_force: 0.202458
  constraint.friction+: 0.107842
  constraint.friction-: -0.105384
  constraint.torso: -0.220844
  constraint.clearance: 0.00556896
  constraint.corner_previous_front: -0.0403054
  constraint.corner_current_front: -3.05194
  constraint.clearance_mid: -4.14288
  constraint.swing_descent: -9.9797
  constraint.impact_friction+: -0.581162
  constraint.impact_friction-: -0.415398
  constraint.liftoff: -0.358751
  constraint.speed_min: 0.999998
