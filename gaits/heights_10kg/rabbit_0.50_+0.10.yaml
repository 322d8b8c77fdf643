format: rcbf-gait-1
model:
  file: models/rabbit.yaml
  load_mass: 10
  load_position: 0.23999999999999999
  rotor_inertia: false
  femur_length: 0.40000000000000002
  tibia_length: 0.40000000000000002
phase:
  theta_plus: -0.37637339742003856
  theta_minus: 0.30262309019047312
bezier:
  degree: 5
  coefficients:
    q31: [-1.1836484494885742, -1.838167891368939, -0.53909550469917034, 0.28124102939540702, 0.26902845667064074, -0.083643398744950859]
    q32: [-0.083643398744950859, -0.71132058912220664, 1.1699002816485258, -1.5, -1.5, -1.1836484494885742]
    q41: [0.94400252825491415, 1.1797984193964428, 0, 0, 1.8942436027464334e-21, 0.10198540198869084]
    q42: [0.10198540198869084, 0.27292668420945304, 1.8, 1.6997172662255489, 1.8, 0.94400252825491415]
properties:
  dtheta_plus: 0.55567219415007818
  step_length: 0.49999999999999989
  step_height: 0.10000000000000001
  step_duration: 1.4282856453925303
  speed: 0.3500700308883849
  max_abs_torque: 94.144015770499465
  min_normal_force_mg: 0.99199632689929718
  max_friction_ratio: 0.35978864148550749
  swing_clearance_mid: 0.25741164251852322
  cost_of_transport: 0.60983818387329214
  torque_cost: 6017.5909524837671
  zero_dynamics_eigenvalue: 0.48800394230887761
  impact_friction_ratio: 0.096669765157175111
  liftoff_velocity: 0.12281570987533441
provenance:
  command: rcbf gait library --clearance-floor 0.06 --descent-rate 0.1 --friction 0.5 --torso-max 0.6 --step-first 0.3 --step-spacing 0.05 --step-count 8 --max-seconds 60 --height-min -0.2 --height-max 0.2 --height-spacing 0.05 --out /tmp/heights_t6 (step 0.5 m, height 0.1 m, degree 5, started from rabbit_0.50_+0.05.yaml)
  rcbf_version: 0.1.0
  git: e2a947f-dirty
  date: 2026-12-22T08:27:51Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 6017.59
  max_constraint_violation: 1.81952e-06
  feasible: true
  evaluations: 3235
  seconds: 0.846233
  nlopt_status: 3
  settings.step_length: 0.5
  settings.step_height: 0.1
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
  constraint.periodicity: -1.81952e-06
  constraint.eigenvalue: -0.411996
  constraint.phase_velocity: -0.54467
  constraint.torque_q31: -0.796196
  constraint.torque_q32: -0.838531
  constraint.torque_q41: -0.606083
  constraint.torque_q42: -0.976452
  constraint.normal_force: -0.791996
  constraint.friction+: -0.356121
  constraint.friction-: -0.231894
  constraint.torso: -4.0723e-13
  constraint.clearance: 9.02056e-14
  constraint.corner_current_back: -4.26529
  constraint.corner_target_near: -2.27756
  constraint.clearance_mid: -4.14823
  constraint.swing_descent: -18.4724
  constraint.impact_friction+: -0.401459
  constraint.impact_friction-: -0.593901
  constraint.liftoff: -0.165597
