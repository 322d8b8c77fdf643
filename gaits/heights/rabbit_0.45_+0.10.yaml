format: rcbf-gait-1
model:
  file: models/rabbit.yaml
  load_mass: 0
  rotor_inertia: false
  femur_length: 0.40000000000000002
  tibia_length: 0.40000000000000002
phase:
  theta_plus: -0.35945042273550942
  theta_minus: 0.24908041727704361
bezier:
  degree: 5
  coefficients:
    q31: [-1.2735504611446204, -2.2572282109793385, -1.1362091627449222, 0.53760585869651378, 0.4408088941428544, -0.27652922753459647]
    q32: [-0.27652922753459647, -1.3692971837653092, -0.051297221311433126, -1.0604760936348554, -1.4075164414111798, -1.2735504611446204]
    q41: [0.90341320631572319, 0.93259313676046485, 0.00042215466094505958, 7.5464656831549943e-07, 2.8642001588267096e-05, 0.12643241912078132]
    q42: [0.12643241912078132, 0.32137485497486334, 1.7971287781974177, 1.7943010755144646, 1.8, 0.90341320631572319]
properties:
  dtheta_plus: 0.4213974752884066
  step_length: 0.45000000000000012
  step_height: 0.10000000000000001
  step_duration: 1.4148358788765438
  speed: 0.3180580919090944
  max_abs_torque: 52.950071197040202
  min_normal_force_mg: 0.72727242781711365
  max_friction_ratio: 0.28349089576835751
  swing_clearance_mid: 0.2307817304758788
  cost_of_transport: 0.61641105198739432
  torque_cost: 3761.1472006021149
  zero_dynamics_eigenvalue: 0.50419957129287463
  impact_friction_ratio: 0.18527057965683824
  liftoff_velocity: 0.17178539407936227
provenance:
  command: rcbf gait library --clearance-floor 0.06 --descent-rate 0.1 --step-first 0.3 --step-spacing 0.05 --step-count 8 --max-seconds 60 --height-min -0.2 --height-max 0.2 --height-spacing 0.05 --out gaits/heights (step 0.45 m, height 0.1 m, degree 5, started from rabbit_0.45_+0.05.yaml)
  rcbf_version: 0.1.0
  git: 90ac1b8-dirty
  date: 2026-12-22T07:15:53Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 3761.15
  max_constraint_violation: 1.38575e-07
  feasible: true
  evaluations: 5461
  seconds: 0.855304
  nlopt_status: 3
  settings.step_length: 0.45
  settings.step_height: 0.1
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
  constraint.periodicity: 1.38575e-07
  constraint.eigenvalue: -0.3958
  constraint.phase_velocity: -2.60998
  constraint.torque_q31: -0.876671
  constraint.torque_q32: -0.954254
  constraint.torque_q41: -0.885777
  constraint.torque_q42: -0.992497
  constraint.normal_force: -0.527272
  constraint.friction+: -0.44885
  constraint.friction-: -0.34373
  constraint.clearance: -3.58062e-05
  constraint.corner_current_back: -4.3592
  constraint.corner_target_near: -2.93492
  constraint.clearance_mid: -3.61563
  constraint.swing_descent: -22.8638
  constraint.impact_friction+: -0.40779
  constraint.impact_friction-: -0.772131
  constraint.liftoff: -0.314821
