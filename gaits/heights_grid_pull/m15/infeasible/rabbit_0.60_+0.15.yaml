format: rcbf-gait-1
model:
  file: models/rabbit.yaml
  load_mass: 15
  load_position: 0.23999999999999999
  rotor_inertia: false
  femur_length: 0.40000000000000002
  tibia_length: 0.40000000000000002
phase:
  theta_plus: -0.46794500779643056
  theta_minus: 0.38802685633117301
bezier:
  degree: 5
  coefficients:
    q31: [-1.3261460459951309, -2.1792566272332587, -0.87527625843887691, 0.48436570962550823, 0.4961084196020783, 0.071983557258774533]
    q32: [0.071983557258774533, -0.59684586208118695, 1.5, -1.5, -1.5, -1.3261460459951309]
    q41: [1.2000012, 1.6906905801439955, 3.4145086040065772e-11, 1.5019368858440587, 0, 0.115685721747396]
    q42: [0.115685721747396, 0.29339111155759839, 1.8, 1.8, 1.7938939377005529, 1.2000012]
properties:
  dtheta_plus: 0.6392278133647904
  step_length: 0.59999999999999987
  step_height: 0.14999999999999999
  step_duration: 365215.74859910144
  speed: 1.6428645322702715e-06
  max_abs_torque: 144.80611773584235
  min_normal_force_mg: 0.89493592085251839
  max_friction_ratio: 0.45670565965521237
  swing_clearance_mid: 0.19380790809754705
  cost_of_transport: 1.1188078443319784
  torque_cost: 5482887653.6575394
  zero_dynamics_eigenvalue: 0.38999331725164604
  impact_friction_ratio: 0.13215761780544419
  liftoff_velocity: 0.05976616289540429
provenance:
  command: rcbf gait library --clearance-floor 0.06 --descent-rate 0.1 --speed-min 0.3 --friction 0.5 --torso-max 0.6 --reach-r1 0.5 --touchdown-forward 0 --contact-pull-mass 200 --step-first 0.3 --step-spacing 0.05 --step-count 8 --max-seconds 60 --height-min -0.2 --height-max 0.2 --height-spacing 0.05 --out gaits/heights_grid_pull --loads 0,5,10,15,20 (load 15 kg) (step 0.6 m, height 0.15 m, degree 5, started from rabbit_0.60_+0.10.yaml)
  rcbf_version: 0.1.0
  git: 36f80cc-dirty
  date: 2026-12-22T13:43:02Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 20932.7
  max_constraint_violation: 0.0479741
  feasible: false
  evaluations: 1511
  seconds: 0.396536
  nlopt_status: 3
  settings.step_length: 0.6
  settings.step_height: 0.15
  settings.stone_width: 0.05
  settings.corner_clearance: 0.02
  settings.speed: free
  settings.reach_R1: 0.5
  settings.speed_min: 0.3
  settings.contact_pull_mass: 200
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
  constraint.periodicity: -0.0479741
  constraint.eigenvalue: -0.510007
  constraint.phase_velocity: -0.0517722
  constraint.torque_q31: -0.165005
  constraint.torque_q32: -0.748974
  constraint.torque_q41: -1.97423e-05
  constraint.torque_q42: -0.967662
  constraint.normal_force: -0.68328
  constraint.friction+: -0.102789
  constraint.friction-: 0.0472426
  constraint.torso: 0.000589365
  constraint.contact_pull: -0.233923
  constraint.reach: -0.000167451
  constraint.clearance: 0.00816797
  constraint.corner_current_back: -3.40333
  constraint.corner_target_near: -3.37578
  constraint.clearance_mid: -2.87616
  constraint.swing_descent: -16.3682
  constraint.touchdown_forward: -3.39612
  constraint.impact_friction+: -0.364672
  constraint.impact_friction-: -0.626708
  constraint.liftoff: -0.0693521
  constraint.speed_min: -0.202302
