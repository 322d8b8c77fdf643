format: rcbf-gait-1
model:
  file: models/rabbit.yaml
  load_mass: 20
  load_position: 0.23999999999999999
  rotor_inertia: false
  femur_length: 0.40000000000000002
  tibia_length: 0.40000000000000002
phase:
  theta_plus: -0.22645704087334509
  theta_minus: 0.55552234396031741
bezier:
  degree: 5
  coefficients:
    q31: [-0.25073910125752447, -0.011870837903016435, 0.075212689251258139, 0.10934546027586674, 0.34842978300049676, 0.5239781186879201]
    q32: [0.5239781186879201, 0.4268449325686739, -0.11977233223678227, -0.87908772976624538, -0.71301737110875685, -0.25073910125752447]
    q41: [0.13237642032773395, -0.043801904397621466, 0, 0, 3.2566431588457721e-17, 0.14690075010416978]
    q42: [0.14690075010416978, 0.55905837994339302, 1.7432319645582239, 1.8, 1.2998296761288191, 0.13237642032773395]
properties:
  dtheta_plus: 1.2097096996537056
  step_length: 0.59999999999999987
  step_height: -0.10000000000000001
  step_duration: 0.70706662139230758
  speed: 0.84857633191412796
  max_abs_torque: 27.547025201495551
  min_normal_force_mg: 0.33882474645948096
  max_friction_ratio: 0.50002645989843475
  swing_clearance_mid: 0.22708015980871391
  cost_of_transport: 0.17904634969439953
  torque_cost: 116.95989892096992
  zero_dynamics_eigenvalue: 0.38557657188315558
  impact_friction_ratio: 0.31573673807731228
  liftoff_velocity: 0.70431252207128336
provenance:
  command: rcbf gait library --clearance-floor 0.06 --descent-rate 0.1 --speed-min 0.3 --friction 0.5 --torso-max 0.6 --reach-r1 0.5 --step-first 0.35 --step-spacing 0.05 --step-count 7 --max-seconds 60 --height-min -0.2 --height-max 0.2 --height-spacing 0.05 --out gaits/heights_grid/m20 --fallback gaits/heights_grid/m15 (step 0.6 m, height -0.1 m, degree 5, started from rabbit_0.60_-0.05.yaml)
  rcbf_version: 0.1.0
  git: 62c4aaf-dirty
  date: 2026-12-22T10:59:14Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 116.96
  max_constraint_violation: 8.9895e-06
  feasible: true
  evaluations: 5187
  seconds: 0.870831
  nlopt_status: 3
  settings.step_length: 0.6
  settings.step_height: -0.1
  settings.stone_width: 0.05
  settings.corner_clearance: 0.02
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
  constraint.periodicity: 6.41616e-07
  constraint.eigenvalue: -0.514423
  constraint.phase_velocity: -13.9408
  constraint.torque_q31: -0.994817
  constraint.torque_q32: -0.992766
  constraint.torque_q41: -0.99934
  constraint.torque_q42: -0.966274
  constraint.normal_force: -0.138825
  constraint.friction+: 8.9895e-06
  constraint.friction-: -0.338834
  constraint.torso: -0.906587
  constraint.reach: -0.4
  constraint.clearance: 9.79461e-07
  constraint.corner_previous_front: -0.29975
  constraint.corner_current_front: -3.45013
  constraint.clearance_mid: -3.5416
  constraint.swing_descent: -2.91342
  constraint.impact_friction+: -0.777884
  constraint.impact_friction-: -0.175713
  constraint.liftoff: -0.292911
  constraint.speed_min: -1.82859
