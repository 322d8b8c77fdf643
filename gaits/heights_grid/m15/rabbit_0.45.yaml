format: rcbf-gait-1
model:
  file: models/rabbit.yaml
  load_mass: 15
  load_position: 0.23999999999999999
  rotor_inertia: false
  femur_length: 0.40000000000000002
  tibia_length: 0.40000000000000002
phase:
  theta_plus: -0.26433459129309866
  theta_minus: 0.30969460598555221
bezier:
  degree: 5
  coefficients:
    q31: [-0.53444178088453187, -0.38841191451597634, -0.16113754117523607, 0.19999036836103734, 0.042939520828704697, 0.18897546216982908]
    q32: [0.18897546216982908, 0.14876512755610793, 0.10277448583196636, -0.1431545795146216, -1.0477589910411267, -0.53444178088453187]
    q41: [0.32785680829342184, 0.12669002188568634, 0.00091032956365533321, 0, 3.0493186101154812e-20, 0.029080716742001734]
    q42: [0.029080716742001734, 0.15396612213566319, 0.92907628943367115, 0.85887021874851355, 1.7282949249474788, 0.32785680829342184]
properties:
  dtheta_plus: 0.83899433799127554
  step_length: 0.44999999999999996
  step_duration: 1.0452133566875794
  speed: 0.43053410781709678
  max_abs_torque: 52.904478905198815
  min_normal_force_mg: 0.81149260045501992
  max_friction_ratio: 0.36075364807261051
  swing_clearance_mid: 0.11187775782274306
  cost_of_transport: 0.23804288962026879
  torque_cost: 428.78664372169828
  zero_dynamics_eigenvalue: 0.61385262275643937
  impact_friction_ratio: 0.39162453849672163
  liftoff_velocity: 0.43387787198499006
provenance:
  command: rcbf gait library --clearance-floor 0.06 --descent-rate 0.1 --speed-min 0.3 --friction 0.5 --torso-max 0.6 --reach-r1 0.5 --step-first 0.3 --step-spacing 0.05 --step-count 8 --max-seconds 60 --height-min -0.2 --height-max 0.2 --height-spacing 0.05 --out gaits/heights_grid --loads 0,5,10,15,20 (load 15 kg) (step 0.45 m, degree 5, built-in initial guess)
  rcbf_version: 0.1.0
  git: 1323ce1-dirty
  date: 2026-12-22T11:14:31Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 428.785
  max_constraint_violation: 4.06267e-06
  feasible: true
  evaluations: 4267
  seconds: 0.657356
  nlopt_status: 3
  settings.step_length: 0.45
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
  constraint.periodicity: -4.06267e-06
  constraint.eigenvalue: -0.286147
  constraint.phase_velocity: -2.11871
  constraint.torque_q31: -0.978575
  constraint.torque_q32: -0.954901
  constraint.torque_q41: -0.990391
  constraint.torque_q42: -0.875604
  constraint.normal_force: -0.61149
  constraint.friction+: -0.112997
  constraint.friction-: -0.39186
  constraint.torso: -0.782671
  constraint.reach: -0.4
  constraint.clearance: -0.0641339
  constraint.clearance_mid: -1.23756
  constraint.swing_descent: -4.95896
  constraint.impact_friction+: -0.830229
  constraint.impact_friction-: -0.100913
  constraint.liftoff: -0.325114
  constraint.speed_min: -0.435145
