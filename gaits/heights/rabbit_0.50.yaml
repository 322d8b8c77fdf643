format: rcbf-gait-1
model:
  file: models/rabbit.yaml
  load_mass: 0
  rotor_inertia: false
  femur_length: 0.40000000000000002
  tibia_length: 0.40000000000000002
phase:
  theta_plus: -0.29519731963531043
  theta_minus: 0.3459192867738049
bezier:
  degree: 5
  coefficients:
    q31: [-0.74096283059037849, -0.65974065216273614, -0.33721935592865648, 0.13143338252825268, -0.06331523531560683, 0.063846938412262355]
    q32: [0.063846938412262355, 0.023357519903643383, -0.24760544011341085, -0.70818410285888633, -1.1359078027625922, -0.74096283059037849]
    q41: [0.36831331667668865, 0.31414967115403397, 7.6762360844920968e-22, 1.3764285392882381e-21, 1.2176098616780567e-21, 0.040926991489637632]
    q42: [0.040926991489637632, 0.18029604332104826, 1.3309279697296323, 1.8, 1.4219326427660774, 0.36831331667668865]
properties:
  dtheta_plus: 0.9993204597096218
  step_length: 0.5
  step_duration: 0.93475853933281816
  speed: 0.53489749380291718
  max_abs_torque: 27.54000068862965
  min_normal_force_mg: 0.51937848311048551
  max_friction_ratio: 0.5557278592209246
  swing_clearance_mid: 0.18164566387436076
  cost_of_transport: 0.16378314921654549
  torque_cost: 307.67174123763891
  zero_dynamics_eigenvalue: 0.52348360388668513
  impact_friction_ratio: 0.41536265652682036
  liftoff_velocity: 0.48488274143322962
provenance:
  command: rcbf gait library --clearance-floor 0.06 --descent-rate 0.1 --step-first 0.3 --step-spacing 0.05 --step-count 8 --max-seconds 60 --height-min -0.2 --height-max 0.2 --height-spacing 0.05 --out gaits/heights (step 0.5 m, degree 5, started from rabbit_0.45.yaml)
  rcbf_version: 0.1.0
  git: 90ac1b8-dirty
  date: 2026-12-22T07:15:42Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 307.67
  max_constraint_violation: 3.4826e-06
  feasible: true
  evaluations: 2346
  seconds: 0.476763
  nlopt_status: 3
  settings.step_length: 0.5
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
  constraint.periodicity: -3.4826e-06
  constraint.eigenvalue: -0.376516
  constraint.phase_velocity: -4.28269
  constraint.torque_q31: -0.967693
  constraint.torque_q32: -0.966291
  constraint.torque_q41: -0.990272
  constraint.torque_q42: -0.984081
  constraint.normal_force: -0.319377
  constraint.friction+: -0.0229934
  constraint.friction-: -0.374684
  constraint.clearance: -0.0851339
  constraint.clearance_mid: -2.63291
  constraint.swing_descent: -4.79564
  constraint.impact_friction+: -0.937691
  constraint.impact_friction-: -0.170513
  constraint.liftoff: -0.317067
