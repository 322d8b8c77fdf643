format: rcbf-gait-1
model:
  file: models/rabbit.yaml
  load_mass: 10
  load_position: 0.23999999999999999
  rotor_inertia: false
  femur_length: 0.40000000000000002
  tibia_length: 0.40000000000000002
phase:
  theta_plus: -0.56142825561503229
  theta_minus: 0.31640976911236418
bezier:
  degree: 5
  coefficients:
    q31: [-1.5479500831564239, -2.2003375221608121, -0.4534162146790145, 0.58173567880335608, -0.47610866759021553, -0.13020996800289109]
    q32: [-0.13020996800289109, 0.14522334554015598, 1.5, -1.499999999996515, -1.4999999999948925, -1.5479500831564239]
    q41: [1.2, 1.4668463177364259, 0, 2.3811256785744028e-12, 1.8, 0.12019581914772688]
    q42: [0.12019581914772688, -1.516349767900359, 1.8, 0.98395855054484183, 1.7163474164146411, 1.2]
properties:
  dtheta_plus: 0.59470998534103914
  step_length: 0.60000000000000009
  step_height: 0.20000000000000001
  step_duration: 706660.16074798594
  speed: 8.4906442067557881e-07
  max_abs_torque: 98.45536914657572
  min_normal_force_mg: 0.48694701610131014
  max_friction_ratio: 0.59402134240102711
  swing_clearance_mid: 0.071494970075809905
  cost_of_transport: 1.1932513890121483
  torque_cost: 6669672356.5219841
  zero_dynamics_eigenvalue: 0.49349999938101213
  impact_friction_ratio: 0.0013558393533518948
  liftoff_velocity: 0.03734520827067097
provenance:
  command: rcbf gait library --clearance-floor 0.06 --descent-rate 0.1 --friction 0.5 --torso-max 0.6 --step-first 0.3 --step-spacing 0.05 --step-count 8 --max-seconds 60 --height-min -0.2 --height-max 0.2 --height-spacing 0.05 --out /tmp/heights_t6 (step 0.6 m, height 0.2 m, degree 5, started from rabbit_0.60_+0.15.yaml)
  rcbf_version: 0.1.0
  git: e2a947f-dirty
  date: 2026-12-22T08:27:59Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 2.38938e+09
  max_constraint_violation: 12.5968
  feasible: false
  evaluations: 443
  seconds: 0.0866543
  nlopt_status: "stopped: nlopt roundoff-limited"
  settings.step_length: 0.6
  settings.step_height: 0.2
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
  constraint.periodicity: -0.280575
  constraint.eigenvalue: -0.4065
  constraint.phase_velocity: 12.5968
  constraint.torque_q31: -0.309779
  constraint.torque_q32: -0.724219
  constraint.torque_q41: 0.0160855
  constraint.torque_q42: -0.925931
  constraint.normal_force: 0.155894
  constraint.friction+: -0.0558557
  constraint.friction-: 0.194718
  constraint.torso: 0.0176051
  constraint.clearance: 0.0562364
  constraint.corner_current_back: -1.31418
  constraint.corner_target_near: -1.25787
  constraint.clearance_mid: -0.429899
  constraint.swing_descent: -12.2001
  constraint.impact_friction+: -0.501355
  constraint.impact_friction-: -0.498644
  constraint.liftoff: -0.0639162
