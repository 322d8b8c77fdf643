format: rcbf-gait-1
model:
  file: models/rabbit.yaml
  load_mass: 15
  load_position: 0.23999999999999999
  rotor_inertia: false
  femur_length: 0.40000000000000002
  tibia_length: 0.40000000000000002
phase:
  theta_plus: -0.41208110491178057
  theta_minus: 0.42824979974427879
bezier:
  degree: 5
  coefficients:
    q31: [-0.97828487060656455, -1.2966951914373319, -0.30357839617601651, 0.2076704437444932, -0.32206069807279342, -0.045651649022516783]
    q32: [-0.045651649022516783, -0.17290767285558004, 0.40089011736092989, -0.10248091934915626, -1.3524072722062379, -0.97828487060656455]
    q41: [0.24839955088802532, 0.65150205368535141, 1.7855454528120651e-18, 0, 0.16302673405410498, 0.063794917032048662]
    q42: [0.063794917032048662, 0.032809197979751785, 1.0606874986091082, 1.1319240202699814, 1.1503282328225182, 0.24839955088802532]
properties:
  dtheta_plus: 0.91118161738140968
  step_length: 0.65000000000000002
  step_duration: 1.2477643298513725
  speed: 0.52093170517017806
  max_abs_torque: 98.189387779761915
  min_normal_force_mg: 0.41307784665711772
  max_friction_ratio: 0.49999912106043015
  swing_clearance_mid: 0.16897244673805728
  cost_of_transport: 0.21488977240989088
  torque_cost: 1655.9394876683807
  zero_dynamics_eigenvalue: 0.45672417324688985
  impact_friction_ratio: 0.50000083985143973
  liftoff_velocity: 0.44448179781721175
provenance:
  command: rcbf gait library --clearance-floor 0.06 --descent-rate 0.1 --speed-min 0.3 --friction 0.5 --torso-max 0.6 --reach-r1 0.5 --step-first 0.3 --step-spacing 0.05 --step-count 8 --max-seconds 60 --height-min -0.2 --height-max 0.2 --height-spacing 0.05 --out gaits/heights_grid --loads 0,5,10,15,20 (load 15 kg) (step 0.65 m, degree 5, started from rabbit_0.60.yaml)
  rcbf_version: 0.1.0
  git: 1323ce1-dirty
  date: 2026-12-22T11:14:33Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 1655.92
  max_constraint_violation: 8.49758e-06
  feasible: true
  evaluations: 1853
  seconds: 0.290232
  nlopt_status: 3
  settings.step_length: 0.65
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
  constraint.periodicity: -8.49758e-06
  constraint.eigenvalue: -0.443276
  constraint.phase_velocity: -2.57658
  constraint.torque_q31: -0.834372
  constraint.torque_q32: -0.571497
  constraint.torque_q41: -0.992986
  constraint.torque_q42: -0.994143
  constraint.normal_force: -0.213072
  constraint.friction+: -2.95983e-07
  constraint.friction-: -0.347449
  constraint.torso: -0.139866
  constraint.reach: -0.4
  constraint.clearance: -0.0182946
  constraint.clearance_mid: -2.37945
  constraint.swing_descent: -2.12397
  constraint.impact_friction+: -0.894428
  constraint.impact_friction-: 7.51186e-07
  constraint.liftoff: -0.22993
  constraint.speed_min: -0.736524
