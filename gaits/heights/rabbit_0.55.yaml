format: rcbf-gait-1
model:
  file: models/rabbit.yaml
  load_mass: 0
  rotor_inertia: false
  femur_length: 0.40000000000000002
  tibia_length: 0.40000000000000002
phase:
  theta_plus: -0.32785713340113243
  theta_minus: 0.38096861447332547
bezier:
  degree: 5
  coefficients:
    q31: [-0.89577612931402184, -0.90859608434275974, -0.47914505779142835, 0.1799560952594115, -0.12770810498265134, -0.0027248470409163561]
    q32: [-0.0027248470409163561, -0.11389174673674556, -0.3200794923844052, -0.59557124453420718, -1.305284668228706, -0.89577612931402184]
    q41: [0.39623471057893933, 0.40731441653020817, 3.5350920053658225e-18, 0, 0, 0.027783641781644428]
    q42: [0.027783641781644428, 0.17896551995209492, 1.306935474055493, 1.7306879451797015, 1.5671722729247737, 0.39623471057893933]
properties:
  dtheta_plus: 0.97596321672025177
  step_length: 0.55000000000000004
  step_duration: 1.0077906897062308
  speed: 0.545748244767298
  max_abs_torque: 36.777941857728095
  min_normal_force_mg: 0.44695682473289888
  max_friction_ratio: 0.59999997083569689
  swing_clearance_mid: 0.1872274792683731
  cost_of_transport: 0.17962665485917501
  torque_cost: 440.71024499060525
  zero_dynamics_eigenvalue: 0.46971764945334887
  impact_friction_ratio: 0.43890035193415361
  liftoff_velocity: 0.47852446058069009
provenance:
  command: rcbf gait library --clearance-floor 0.06 --descent-rate 0.1 --step-first 0.3 --step-spacing 0.05 --step-count 8 --max-seconds 60 --height-min -0.2 --height-max 0.2 --height-spacing 0.05 --out gaits/heights (step 0.55 m, degree 5, started from rabbit_0.50.yaml)
  rcbf_version: 0.1.0
  git: 90ac1b8-dirty
  date: 2026-12-22T07:15:42Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 440.709
  max_constraint_violation: 2.23009e-06
  feasible: true
  evaluations: 2091
  seconds: 0.335481
  nlopt_status: 3
  settings.step_length: 0.55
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
  constraint.periodicity: -2.23009e-06
  constraint.eigenvalue: -0.430282
  constraint.phase_velocity: -4.39406
  constraint.torque_q31: -0.963063
  constraint.torque_q32: -0.939883
  constraint.torque_q41: -0.991314
  constraint.torque_q42: -0.978434
  constraint.normal_force: -0.246956
  constraint.friction+: 2.53819e-07
  constraint.friction-: -0.389817
  constraint.clearance: -0.118156
  constraint.clearance_mid: -2.74455
  constraint.swing_descent: -5.05736
  constraint.impact_friction+: -0.951306
  constraint.impact_friction-: -0.147517
  constraint.liftoff: -0.297267
