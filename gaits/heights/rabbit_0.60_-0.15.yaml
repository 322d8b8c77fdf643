format: rcbf-gait-1
model:
  file: models/rabbit.yaml
  load_mass: 0
  rotor_inertia: false
  femur_length: 0.40000000000000002
  tibia_length: 0.40000000000000002
phase:
  theta_plus: -0.17048868531386296
  theta_minus: 0.63097597576571451
bezier:
  degree: 5
  coefficients:
    q31: [-0.17055551589206153, 0.055053546196931313, 0.23060469129817923, 0.31734271123789148, 0.43204020789090675, 0.53301888834829958]
    q32: [0.53301888834829958, 0.44459598081476376, -0.0035036247148384184, -0.64287806416820203, -0.48622749865069276, -0.17055551589206153]
    q41: [0.15564282380201844, 0.009483368664280456, 0, 0, 0.16973404696305089, 0.35142333748045118]
    q42: [0.35142333748045118, 0.72986765105029405, 1.8, 1.8, 1.1800381905684958, 0.15564282380201844]
properties:
  dtheta_plus: 1.2967444409123108
  step_length: 0.59999999999999987
  step_height: -0.14999999999999999
  step_duration: 0.60079834013291267
  speed: 0.99867120116753949
  max_abs_torque: 27.683096931099342
  min_normal_force_mg: 0.19710320303197504
  max_friction_ratio: 0.60004966377366209
  swing_clearance_mid: 0.24287739588413682
  cost_of_transport: 0.14818890733223467
  torque_cost: 88.517491157296035
  zero_dynamics_eigenvalue: 0.32299100682810356
  impact_friction_ratio: 0.31651520853392551
  liftoff_velocity: 0.79267527171801655
provenance:
  command: rcbf gait library --clearance-floor 0.06 --descent-rate 0.1 --step-first 0.3 --step-spacing 0.05 --step-count 8 --max-seconds 60 --height-min -0.2 --height-max 0.2 --height-spacing 0.05 --out gaits/heights (step 0.6 m, height -0.15 m, degree 5, started from rabbit_0.60_-0.10.yaml)
  rcbf_version: 0.1.0
  git: 90ac1b8-dirty
  date: 2026-12-22T07:15:58Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 88.5175
  max_constraint_violation: 9.95374e-06
  feasible: true
  evaluations: 482
  seconds: 0.075667
  nlopt_status: 3
  settings.step_length: 0.6
  settings.step_height: -0.15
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
  constraint.periodicity: 5.65739e-07
  constraint.eigenvalue: -0.577009
  constraint.phase_velocity: -23.3161
  constraint.torque_q31: -0.996711
  constraint.torque_q32: -0.995532
  constraint.torque_q41: -0.99898
  constraint.torque_q42: -0.96594
  constraint.normal_force: 2.79265e-06
  constraint.friction+: 9.95374e-06
  constraint.friction-: -0.199735
  constraint.clearance: 3.0694e-07
  constraint.corner_previous_front: -0.16973
  constraint.corner_current_front: -3.51688
  constraint.clearance_mid: -3.85755
  constraint.swing_descent: -4.32003
  constraint.impact_friction+: -0.873791
  constraint.impact_friction-: -0.27027
  constraint.liftoff: -0.302387
