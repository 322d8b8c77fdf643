format: rcbf-gait-1
model:
  file: models/rabbit.yaml
  load_mass: 10
  load_position: 0.23999999999999999
  rotor_inertia: false
  femur_length: 0.40000000000000002
  tibia_length: 0.40000000000000002
phase:
  theta_plus: -0.5102264712838519
  theta_minus: 0.22487123764949929
bezier:
  degree: 5
  coefficients:
    q31: [-1.1081583729759223, -2.4665168314223846, -0.57982089445196594, -0.065477212881515881, 1.2869224038314764, 0.12967755994283037]
    q32: [0.12967755994283037, -1.2323596459202404, 1.5, -1.4999999999977236, -1.4999999999984914, -1.1081583729759223]
    q41: [1.2000012, 1.4355160357883063, 7.5672974648852137e-13, 3.239760890116905e-12, 3.589281649674092e-13, 0.19452475202919656]
    q42: [0.19452475202919656, 0.41313373995321057, 1.8, 0.13396841657453459, 1.2028440361598178, 1.2000012]
properties:
  dtheta_plus: 0
  step_length: 0.49999999999999983
  step_height: 0.20000000000000001
  step_duration: 735097.70893335179
  speed: 6.801816873099964e-07
  max_abs_torque: 213.28561121714881
  min_normal_force_mg: 0.71234025236062704
  max_friction_ratio: 1.1903924451938628
  swing_clearance_mid: 0.070824448966580633
  cost_of_transport: 2.4387503810184774
  torque_cost: 22812683551.959579
  zero_dynamics_eigenvalue: 0.52046311214115604
  impact_friction_ratio: 0.50000529943265482
  liftoff_velocity: 0
provenance:
  command: rcbf gait library --clearance-floor 0.06 --descent-rate 0.1 --friction 0.5 --torso-max 0.6 --step-first 0.3 --step-spacing 0.05 --step-count 8 --max-seconds 60 --height-min -0.2 --height-max 0.2 --height-spacing 0.05 --out /tmp/heights_t6 (step 0.5 m, height 0.2 m, degree 5, started from rabbit_0.50_+0.10.yaml)
  rcbf_version: 0.1.0
  git: e2a947f-dirty
  date: 2026-12-22T08:27:53Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 26773
  max_constraint_violation: 1.15174
  feasible: false
  evaluations: 764
  seconds: 0.324192
  nlopt_status: "stopped: nlopt roundoff-limited"
  settings.step_length: 0.5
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
  constraint.periodicity: -0.656206
  constraint.eigenvalue: -0.379537
  constraint.phase_velocity: 0.39974
  constraint.torque_q31: 1.15174
  constraint.torque_q32: -0.00897779
  constraint.torque_q41: -0.541268
  constraint.torque_q42: -0.934235
  constraint.normal_force: -0.653448
  constraint.friction+: 0.217837
  constraint.friction-: 0.0241733
  constraint.torso: 0.0556477
  constraint.clearance: 0.127007
  constraint.corner_current_back: -1.14743
  constraint.corner_target_near: -1.1915
  constraint.clearance_mid: -0.416489
  constraint.swing_descent: -36.3508
  constraint.impact_friction+: 4.73995e-06
  constraint.impact_friction-: -0.89443
  constraint.liftoff: -0.2011
