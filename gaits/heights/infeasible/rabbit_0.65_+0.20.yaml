format: rcbf-gait-1
model:
  file: models/rabbit.yaml
  load_mass: 0
  rotor_inertia: false
  femur_length: 0.40000000000000002
  tibia_length: 0.40000000000000002
phase:
  theta_plus: -0.6620970461605038
  theta_minus: 0.25713741921984845
bezier:
  degree: 5
  coefficients:
    q31: [-0.69373700502163882, -2.3910673565642186, 0.89079929622070142, -1.0363437295871711, 0.81047612073440789, 0.61758242516064521]
    q32: [0.61758242516064521, 0.20192046060102381, 1.2176799779323166, -0.75523947736402819, -0.21667996856790497, -0.69373700502163882]
    q41: [0.86327991772226986, 1.2269316439728288, 0.17237645630300069, 0.037597255528181869, 1.8, 0.079109988118406499]
    q42: [0.079109988118406499, -2.155916725580493, 1.7407373031201847, 1.7300949755048538, 1.7999999999636209, 0.86327991772226986]
properties:
  dtheta_plus: 0
  step_length: 0.65000000000000002
  step_height: 0.20000000000000001
  step_duration: 919234.46538035595
  speed: 7.0711012748096476e-07
  max_abs_torque: 50.578143695921781
  min_normal_force_mg: 0.66401016090632425
  max_friction_ratio: 0.51237586030370941
  swing_clearance_mid: 0.13891765644888987
  cost_of_transport: 0.72820113204714287
  torque_cost: 4073361954.6486425
  zero_dynamics_eigenvalue: 0.74513296365264448
  impact_friction_ratio: 0.28351716420139722
  liftoff_velocity: 0
provenance:
  command: rcbf gait library --clearance-floor 0.06 --descent-rate 0.1 --step-first 0.3 --step-spacing 0.05 --step-count 8 --max-seconds 60 --height-min -0.2 --height-max 0.2 --height-spacing 0.05 --out gaits/heights (step 0.65 m, height 0.2 m, degree 5, started from rabbit_0.65_+0.15.yaml)
  rcbf_version: 0.1.0
  git: 90ac1b8-dirty
  date: 2026-12-22T07:16:00Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 423599
  max_constraint_violation: 196.623
  feasible: false
  evaluations: 875
  seconds: 0.163162
  nlopt_status: 3
  settings.step_length: 0.65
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
  constraint.periodicity: -0.495617
  constraint.eigenvalue: -0.154867
  constraint.phase_velocity: -34.7816
  constraint.torque_q31: 196.623
  constraint.torque_q32: 46.5118
  constraint.torque_q41: 109.196
  constraint.torque_q42: 5.29347
  constraint.normal_force: 3.34938
  constraint.friction+: 5.74794
  constraint.friction-: 4.29315
  constraint.clearance: 0.0346251
  constraint.corner_current_back: -2.81579
  constraint.corner_target_near: 4.36098e-06
  constraint.clearance_mid: -1.77835
  constraint.swing_descent: -13.4151
  constraint.impact_friction+: -0.850014
  constraint.impact_friction-: -0.304482
  constraint.liftoff: -0.137314
