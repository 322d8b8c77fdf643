format: rcbf-gait-1
model:
  file: models/rabbit.yaml
  load_mass: 15
  load_position: 0.23999999999999999
  rotor_inertia: false
  femur_length: 0.40000000000000002
  tibia_length: 0.40000000000000002
phase:
  theta_plus: -0.20401261058734801
  theta_minus: 0.23912940137560762
bezier:
  degree: 5
  coefficients:
    q31: [-0.36476122032830754, -0.12559011624813751, -0.021276620427171104, 0.04277634238292366, 0.057943223105019613, 0.16977631026766396]
    q32: [0.16977631026766396, 0.19808584720049968, -0.14687828249205478, -0.81422417935818936, -0.7865215835074908, -0.36476122032830754]
    q41: [0.26397328896588373, 0.0094503743737731072, 0, 6.248094611678042e-20, 1.9556248262597617e-16, 0.08118225169985202]
    q42: [0.08118225169985202, 0.21911770421603299, 1.462361027941856, 1.8, 1.2421809169785678, 0.26397328896588373]
properties:
  dtheta_plus: 0.87798469344145191
  step_length: 0.34999999999999998
  step_duration: 0.85250004913042421
  speed: 0.41055716108991497
  max_abs_torque: 20.516686120738854
  min_normal_force_mg: 0.94789931878005029
  max_friction_ratio: 0.31424986971024915
  swing_clearance_mid: 0.17358455315940574
  cost_of_transport: 0.17547486976914475
  torque_cost: 162.94136721278272
  zero_dynamics_eigenvalue: 0.7048540669119997
  impact_friction_ratio: 0.31570623376223034
  liftoff_velocity: 0.43137694027166301
provenance:
  command: rcbf gait library --clearance-floor 0.06 --descent-rate 0.1 --speed-min 0.3 --friction 0.5 --torso-max 0.6 --step-first 0.35 --step-spacing 0.05 --step-count 7 --max-seconds 60 --height-min -0.2 --height-max 0.2 --height-spacing 0.05 --out gaits/heights_grid/m15 (step 0.35 m, degree 5, started from rabbit_0.40.yaml)
  rcbf_version: 0.1.0
  git: 5f7d850-dirty
  date: 2026-12-22T10:33:14Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 162.941
  max_constraint_violation: 2.95797e-06
  feasible: true
  evaluations: 581
  seconds: 0.133559
  nlopt_status: 3
  settings.step_length: 0.35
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
  constraint.periodicity: -2.95797e-06
  constraint.eigenvalue: -0.195146
  constraint.phase_velocity: -1.97331
  constraint.torque_q31: -0.990205
  constraint.torque_q32: -0.993905
  constraint.torque_q41: -0.997625
  constraint.torque_q42: -0.981292
  constraint.normal_force: -0.747895
  constraint.friction+: -0.19785
  constraint.friction-: -0.354497
  constraint.torso: -0.913914
  constraint.clearance: -3.72022e-07
  constraint.clearance_mid: -2.47169
  constraint.swing_descent: -4.35002
  constraint.impact_friction+: -0.777862
  constraint.impact_friction-: -0.175744
  constraint.liftoff: -0.363147
  constraint.speed_min: -0.368542
