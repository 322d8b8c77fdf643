format: rcbf-gait-1
model:
  file: models/rabbit.yaml
  load_mass: 10
  load_position: 0.23999999999999999
  rotor_inertia: false
  femur_length: 0.40000000000000002
  tibia_length: 0.40000000000000002
phase:
  theta_plus: -0.079135393702895171
  theta_minus: 0.3512910122005406
bezier:
  degree: 5
  coefficients:
    q31: [-0.011532577918346748, 0.16289620592447121, -0.060343669137491174, 0.19525660667704614, 0.042971291560193518, -0.06051307374837156]
    q32: [-0.06051307374837156, -0.24119358700445015, -0.92731603365541759, -0.43886638096972197, -0.21329255534414532, -0.011532577918346748]
    q41: [0.11071852778360311, -0.13009055418776644, 0, 0.24712324104306371, 0.72203431102056614, 1.0695323312505243]
    q42: [1.0695323312505243, 1.5016141084970795, 1.8, 1.6558782246658754, 0.84980107300717977, 0.11071852778360311]
properties:
  dtheta_plus: 0.52094991316612949
  step_length: 0.30000000000000004
  step_height: -0.14999999999999999
  step_duration: 0.66702304638449705
  speed: 0.4497595722158434
  max_abs_torque: 15.139723342735714
  min_normal_force_mg: 0.19969077980879443
  max_friction_ratio: 0.20313895567706511
  swing_clearance_mid: 0.21081668615216523
  cost_of_transport: 0.33224927270422761
  torque_cost: 240.06239576246037
  zero_dynamics_eigenvalue: 0.25600077591996978
  impact_friction_ratio: 0.12846813040177715
  liftoff_velocity: 0.66216818506019515
provenance:
  command: rcbf gait library --clearance-floor 0.06 --descent-rate 0.1 --friction 0.5 --torso-max 0.6 --step-first 0.3 --step-spacing 0.05 --step-count 8 --max-seconds 60 --height-min -0.2 --height-max 0.2 --height-spacing 0.05 --out /tmp/heights_t6 (step 0.3 m, height -0.15 m, degree 5, started from rabbit_0.30_-0.10.yaml)
  rcbf_version: 0.1.0
  git: e2a947f-dirty
  date: 2026-12-22T08:27:39Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 240.062
  max_constraint_violation: 5.30904e-06
  feasible: true
  evaluations: 4620
  seconds: 1.60945
  nlopt_status: 3
  settings.step_length: 0.3
  settings.step_height: -0.15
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
  constraint.periodicity: -1.28899e-06
  constraint.eigenvalue: -0.643999
  constraint.phase_velocity: -2.40374
  constraint.torque_q31: -0.994625
  constraint.torque_q32: -0.992582
  constraint.torque_q41: -0.989813
  constraint.torque_q42: -0.993275
  constraint.normal_force: 5.30904e-06
  constraint.friction+: -0.0942792
  constraint.friction-: -0.0652492
  constraint.torso: -0.788123
  constraint.clearance: -8.8213e-07
  constraint.corner_previous_front: -0.184447
  constraint.corner_current_front: -3.07696
  constraint.clearance_mid: -3.21633
  constraint.swing_descent: -9.87455
  constraint.impact_friction+: -0.623345
  constraint.impact_friction-: -0.368503
  constraint.liftoff: -0.422368
