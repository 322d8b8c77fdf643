format: rcbf-gait-1
model:
  file: models/rabbit.yaml
  load_mass: 20
  load_position: 0.23999999999999999
  rotor_inertia: false
  femur_length: 0.40000000000000002
  tibia_length: 0.40000000000000002
phase:
  theta_plus: -0.30645278038662105
  theta_minus: 0.33195711561818114
bezier:
  degree: 5
  coefficients:
    q31: [-0.61108164463804249, -0.537914128745272, -0.11191171639327141, 0.10190143474768326, -0.049853277312021681, 0.14615648569147885]
    q32: [0.14615648569147885, 0.11388380353938884, 0.23508660325664515, -0.4553640727231526, -1.0814842887360414, -0.61108164463804249]
    q41: [0.26030731043315147, 0.23059791434242166, 1.2970192004831474e-21, 0, 0, 0.022650841783713124]
    q42: [0.022650841783713124, 0.16353545470004299, 0.9079875067926827, 0.98250385219139991, 1.2973396368941075, 0.26030731043315147]
properties:
  dtheta_plus: 0.89452577812210388
  step_length: 0.5
  step_duration: 1.144645006512619
  speed: 0.43681665246008988
  max_abs_torque: 40.345941988581906
  min_normal_force_mg: 0.70237799946587898
  max_friction_ratio: 0.49997563870189965
  swing_clearance_mid: 0.095662011250132628
  cost_of_transport: 0.18825159556172369
  torque_cost: 643.06766794083762
  zero_dynamics_eigenvalue: 0.58408616083576714
  impact_friction_ratio: 0.37648962172060291
  liftoff_velocity: 0.42500215911581307
provenance:
  command: rcbf gait library --clearance-floor 0.06 --descent-rate 0.1 --speed-min 0.3 --friction 0.5 --torso-max 0.6 --reach-r1 0.5 --step-first 0.35 --step-spacing 0.05 --step-count 7 --max-seconds 60 --height-min -0.2 --height-max 0.2 --height-spacing 0.05 --out gaits/heights_grid/m20 --fallback gaits/heights_grid/m15 (step 0.5 m, degree 5, started from rabbit_0.45.yaml)
  rcbf_version: 0.1.0
  git: 62c4aaf-dirty
  date: 2026-12-22T10:58:58Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 643.064
  max_constraint_violation: 3.76594e-06
  feasible: true
  evaluations: 4474
  seconds: 0.704253
  nlopt_status: 3
  settings.step_length: 0.5
  settings.speed: free
  settings.reach_R1: 0.5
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
  constraint.periodicity: -3.76594e-06
  constraint.eigenvalue: -0.315914
  constraint.phase_velocity: -1.47077
  constraint.torque_q31: -0.943483
  constraint.torque_q32: -0.927653
  constraint.torque_q41: -0.988444
  constraint.torque_q42: -0.95527
  constraint.normal_force: -0.502374
  constraint.friction+: -1.59497e-05
  constraint.friction-: -0.457405
  constraint.torso: -0.686936
  constraint.reach: -0.4
  constraint.clearance: -0.0738341
  constraint.clearance_mid: -0.91324
  constraint.swing_descent: -3.24003
  constraint.impact_friction+: -0.82028
  constraint.impact_friction-: -0.11559
  constraint.liftoff: -0.274187
  constraint.speed_min: -0.456089
