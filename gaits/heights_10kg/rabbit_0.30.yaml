format: rcbf-gait-1
model:
  file: models/rabbit.yaml
  load_mass: 10
  load_position: 0.23999999999999999
  rotor_inertia: false
  femur_length: 0.40000000000000002
  tibia_length: 0.40000000000000002
phase:
  theta_plus: -0.17285693340274655
  theta_minus: 0.2067129152903382
bezier:
  degree: 5
  coefficients:
    q31: [-0.31795859234139046, -0.079205255897958154, -0.0045040393200545242, 0.038144536738717316, 0.074217873382138366, 0.12185046731232149]
    q32: [0.12185046731232149, 0.10348493638859851, -0.36437402598596924, -0.8184498021297717, -0.70220511535617258, -0.31795859234139046]
    q41: [0.27528859035343745, -0.003686721149110006, 5.7476108850210194e-17, 0, 0, 0.15481016843218301]
    q42: [0.15481016843218301, 0.36424113888751897, 1.7999999999999992, 1.8, 1.1936290738038919, 0.27528859035343745]
properties:
  dtheta_plus: 0.80523782146590517
  step_length: 0.29999999999999999
  step_duration: 0.75497798868823973
  speed: 0.39736257810806436
  max_abs_torque: 17.833216227874551
  min_normal_force_mg: 0.75429865304852461
  max_friction_ratio: 0.31094317853049941
  swing_clearance_mid: 0.19937166970571574
  cost_of_transport: 0.1744821911309925
  torque_cost: 119.5297486840463
  zero_dynamics_eigenvalue: 0.70497346076499467
  impact_friction_ratio: 0.2926525497430103
  liftoff_velocity: 0.44638432155332847
provenance:
  command: rcbf gait library --clearance-floor 0.06 --descent-rate 0.1 --friction 0.5 --step-first 0.3 --step-spacing 0.05 --step-count 8 --max-seconds 60 --height-min -0.2 --height-max 0.2 --height-spacing 0.05 --out /tmp/heights_m10f (step 0.3 m, degree 5, started from rabbit_0.35.yaml)
  rcbf_version: 0.1.0
  git: 1920049-dirty
  date: 2026-12-22T08:05:15Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 119.53
  max_constraint_violation: 3.85823e-07
  feasible: true
  evaluations: 516
  seconds: 0.0953386
  nlopt_status: 3
  settings.step_length: 0.3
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
  constraint.periodicity: 3.20643e-07
  constraint.eigenvalue: -0.195027
  constraint.phase_velocity: -2.11519
  constraint.torque_q31: -0.99431
  constraint.torque_q32: -0.997501
  constraint.torque_q41: -0.99813
  constraint.torque_q42: -0.985866
  constraint.normal_force: -0.554299
  constraint.friction+: -0.168698
  constraint.friction-: -0.327708
  constraint.clearance: 3.85823e-07
  constraint.clearance_mid: -2.98743
  constraint.swing_descent: -5.56767
  constraint.impact_friction+: -0.760745
  constraint.impact_friction-: -0.199001
  constraint.liftoff: -0.422276
