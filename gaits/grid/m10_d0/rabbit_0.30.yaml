format: rcbf-gait-1
model:
  file: models/rabbit.yaml
  load_mass: 10
  load_position: 0
  rotor_inertia: false
  femur_length: 0.40000000000000002
  tibia_length: 0.40000000000000002
phase:
  theta_plus: -0.17344235101315114
  theta_minus: 0.20613751301484762
bezier:
  degree: 5
  coefficients:
    q31: [-0.32270596116329942, -0.079584209015619967, -0.009060515703204184, 0.061165152401705496, 0.082550136998425575, 0.11479606335189346]
    q32: [0.11479606335189346, 0.10032499387527838, -0.36897352180118681, -0.79247569045779143, -0.71173151927731293, -0.32270596116329942]
    q41: [0.27390784411077951, -0.018630705118505286, 7.3054928882597454e-16, 9.4749778278290405e-17, 2.8628214953966017e-16, 0.15806352313639127]
    q42: [0.15806352313639127, 0.35344648468789835, 1.7999999999999996, 1.7999999999999998, 1.2486723656521523, 0.27390784411077951]
properties:
  dtheta_plus: 0.80738281981721394
  step_length: 0.29999999999999999
  step_duration: 0.73589775701312787
  speed: 0.40766532733792288
  max_abs_torque: 16.475798175768812
  min_normal_force_mg: 0.72018072191301763
  max_friction_ratio: 0.29109943646544045
  swing_clearance_mid: 0.20136105376805238
  cost_of_transport: 0.16776527997523275
  torque_cost: 106.76756706631188
  zero_dynamics_eigenvalue: 0.7054231851792846
  impact_friction_ratio: 0.29335238851653023
  liftoff_velocity: 0.45013648898617259
provenance:
  command: rcbf gait grid --clearance-floor 0.06 --descent-rate 0.1 --out gaits/grid (load 10 kg at 0 m) (step 0.3 m, degree 5, started from the neighbouring load's rabbit_0.30.yaml)
  rcbf_version: 0.1.0
  git: ac2c052-dirty
  date: 2026-12-17T05:56:35Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 106.768
  max_constraint_violation: 3.44803e-07
  feasible: true
  evaluations: 544
  seconds: 0.281084
  nlopt_status: 3
  settings.step_length: 0.3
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
  constraint.periodicity: 1.91099e-07
  constraint.eigenvalue: -0.194577
  constraint.phase_velocity: -2.42652
  constraint.torque_q31: -0.994188
  constraint.torque_q32: -0.997686
  constraint.torque_q41: -0.999227
  constraint.torque_q42: -0.987935
  constraint.normal_force: -0.520181
  constraint.friction+: -0.306287
  constraint.friction-: -0.386777
  constraint.clearance: 3.44803e-07
  constraint.clearance_mid: -3.02722
  constraint.swing_descent: -5.77373
  constraint.impact_friction+: -0.857229
  constraint.impact_friction-: -0.294248
  constraint.liftoff: -0.45197
