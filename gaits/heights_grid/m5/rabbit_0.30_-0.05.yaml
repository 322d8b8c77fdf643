format: rcbf-gait-1
model:
  file: models/rabbit.yaml
  load_mass: 5
  load_position: 0.23999999999999999
  rotor_inertia: false
  femur_length: 0.40000000000000002
  tibia_length: 0.40000000000000002
phase:
  theta_plus: -0.12197885705459488
  theta_minus: 0.26700336012101927
bezier:
  degree: 5
  coefficients:
    q31: [-0.14603748937821892, 0.05074115760732531, 0.083592208255778844, 0.068571864106600405, 0.092669376527488898, 0.03843920438125166]
    q32: [0.03843920438125166, -0.092903717477243256, -0.46708732245675705, -0.77262489308825155, -0.3953156510241298, -0.14603748937821892]
    q41: [0.14847162329040198, -0.060346168088764029, 2.8780565164610444e-18, 6.2675612017074891e-19, 0.24049459986053998, 0.55748267012268915]
    q42: [0.55748267012268915, 0.97351958261860483, 1.8, 1.6732002392842524, 0.82352239175305408, 0.14847162329040198]
properties:
  dtheta_plus: 0.76633814953906576
  step_length: 0.29999999999999993
  step_height: -0.050000000000000003
  step_duration: 0.56533328950386041
  speed: 0.53066041849982259
  max_abs_torque: 12.772687807678512
  min_normal_force_mg: 0.19955701900093087
  max_friction_ratio: 0.33439127975126398
  swing_clearance_mid: 0.19598520905907149
  cost_of_transport: 0.13343229057906986
  torque_cost: 54.714302558982432
  zero_dynamics_eigenvalue: 0.46575177074056667
  impact_friction_ratio: 0.21290189664258558
  liftoff_velocity: 0.6941586290260805
provenance:
  command: rcbf gait library --clearance-floor 0.06 --descent-rate 0.1 --speed-min 0.3 --friction 0.5 --torso-max 0.6 --step-first 0.3 --step-spacing 0.05 --step-count 8 --max-seconds 60 --height-min -0.2 --height-max 0.2 --height-spacing 0.05 --out gaits/heights_grid/m5 (step 0.3 m, height -0.05 m, degree 5, started from rabbit_0.30.yaml)
  rcbf_version: 0.1.0
  git: 5f7d850-dirty
  date: 2026-12-22T10:32:15Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 54.714
  max_constraint_violation: 8.95885e-06
  feasible: true
  evaluations: 1343
  seconds: 0.321975
  nlopt_status: 3
  settings.step_length: 0.3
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
  constraint.periodicity: -6.65103e-06
  constraint.eigenvalue: -0.434248
  constraint.phase_velocity: -5.61206
  constraint.torque_q31: -0.999251
  constraint.torque_q32: -0.992749
  constraint.torque_q41: -0.999203
  constraint.torque_q42: -0.997521
  constraint.normal_force: 8.95885e-06
  constraint.friction+: -0.03312
  constraint.friction-: -0.166871
  constraint.torso: -0.909779
  constraint.clearance: -3.89132e-07
  constraint.corner_previous_front: -0.585861
  constraint.corner_current_front: -2.49634
  constraint.clearance_mid: -2.9197
  constraint.swing_descent: -6.47852
  constraint.impact_friction+: -0.697274
  constraint.impact_friction-: -0.280805
  constraint.liftoff: -0.527511
  constraint.speed_min: -0.768882
