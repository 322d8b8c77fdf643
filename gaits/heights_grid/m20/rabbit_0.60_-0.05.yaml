format: rcbf-gait-1
model:
  file: models/rabbit.yaml
  load_mass: 20
  load_position: 0.23999999999999999
  rotor_inertia: false
  femur_length: 0.40000000000000002
  tibia_length: 0.40000000000000002
phase:
  theta_plus: -0.29975167682606391
  theta_minus: 0.47306403539631248
bezier:
  degree: 5
  coefficients:
    q31: [-0.44616373441965029, -0.34107752343136066, 0.068875485659219401, -0.0034309246965684194, 0.15174331512711442, 0.3910501171812405]
    q32: [0.3910501171812405, 0.3054779592824281, 0.39686956127297068, -0.99984641191585344, -0.904360695899734, -0.44616373441965029]
    q41: [0.15313808507981816, 0.068834697232174738, 3.0295403907970933e-17, 0, 6.8694372022323757e-17, 0.024341806322789369]
    q42: [0.024341806322789369, 0.2530984886992087, 1.0589419018521264, 1.7999999999999998, 1.221974715307709, 0.15313808507981816]
properties:
  dtheta_plus: 0.97905030319496367
  step_length: 0.59999999999999998
  step_height: -0.050000000000000003
  step_duration: 1.0675716151052965
  speed: 0.56202318562096731
  max_abs_torque: 26.699027329605691
  min_normal_force_mg: 0.68910111917935601
  max_friction_ratio: 0.49999998260685002
  swing_clearance_mid: 0.167001301951753
  cost_of_transport: 0.16083527041073381
  torque_cost: 304.73535487156875
  zero_dynamics_eigenvalue: 0.45014668174026484
  impact_friction_ratio: 0.38995522647048575
  liftoff_velocity: 0.53053036784632246
provenance:
  command: rcbf gait library --clearance-floor 0.06 --descent-rate 0.1 --speed-min 0.3 --friction 0.5 --torso-max 0.6 --step-first 0.35 --step-spacing 0.05 --step-count 7 --max-seconds 60 --height-min -0.2 --height-max 0.2 --height-spacing 0.05 --out gaits/heights_grid/m20 (step 0.6 m, height -0.05 m, degree 5, started from rabbit_0.60.yaml)
  rcbf_version: 0.1.0
  git: 5f7d850-dirty
  date: 2026-12-22T10:33:52Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 304.734
  max_constraint_violation: 2.20472e-06
  feasible: true
  evaluations: 814
  seconds: 0.130444
  nlopt_status: 3
  settings.step_length: 0.6
  settings.step_height: -0.05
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
  constraint.periodicity: -2.20472e-06
  constraint.eigenvalue: -0.449853
  constraint.phase_velocity: -3.2903
  constraint.torque_q31: -0.968735
  constraint.torque_q32: -0.990157
  constraint.torque_q41: -0.999187
  constraint.torque_q42: -0.984569
  constraint.normal_force: -0.4891
  constraint.friction+: 4.70329e-08
  constraint.friction-: -0.431466
  constraint.torso: -0.793118
  constraint.clearance: -1.13023e-09
  constraint.corner_previous_front: -0.770826
  constraint.corner_current_front: -2.41755
  constraint.clearance_mid: -2.34003
  constraint.swing_descent: -2.03466
  constraint.impact_friction+: -0.829143
  constraint.impact_friction-: -0.102525
  constraint.liftoff: -0.262704
  constraint.speed_min: -0.873424
