format: rcbf-gait-1
model:
  file: models/rabbit.yaml
  load_mass: 10
  load_position: 0.23999999999999999
  rotor_inertia: false
  femur_length: 0.40000000000000002
  tibia_length: 0.40000000000000002
phase:
  theta_plus: -0.43230428380066921
  theta_minus: 0.39326087310514463
bezier:
  degree: 5
  coefficients:
    q31: [-1.2491846684273724, -1.7386021780435055, -1.2555670789076552, 1.1624203751165101, -0.08676671217951458, 0.01156857243296372]
    q32: [0.01156857243296372, 0.011554675435286968, 0.3797264639578522, -0.65389532941620465, -1.5, -1.2491846684273724]
    q41: [1.0006512579186921, 1.3993262899303023, 1.9984683599281149e-21, 2.4749243927586588e-21, 0.59312236061815959, 0.13027509000964754]
    q42: [0.13027509000964754, -0.43836145551577754, 1.8, 1.6644526819351004, 1.8, 1.0006512579186921]
properties:
  dtheta_plus: 0.86300604379578083
  step_length: 0.60000000000000009
  step_height: 0.10000000000000001
  step_duration: 1.4039486841301259
  speed: 0.42736604747897516
  max_abs_torque: 138.88912059982516
  min_normal_force_mg: 0.76151394296124608
  max_friction_ratio: 0.47359694018660747
  swing_clearance_mid: 0.22635229604785864
  cost_of_transport: 0.49001719869601768
  torque_cost: 6376.8524290137011
  zero_dynamics_eigenvalue: 0.45750324050309904
  impact_friction_ratio: 0.10548954295132741
  liftoff_velocity: 0.092456911208819215
provenance:
  command: rcbf gait library --clearance-floor 0.06 --descent-rate 0.1 --friction 0.5 --torso-max 0.6 --step-first 0.3 --step-spacing 0.05 --step-count 8 --max-seconds 60 --height-min -0.2 --height-max 0.2 --height-spacing 0.05 --out /tmp/heights_t6 (step 0.6 m, height 0.1 m, degree 5, started from rabbit_0.60_+0.05.yaml)
  rcbf_version: 0.1.0
  git: e2a947f-dirty
  date: 2026-12-22T08:27:58Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 6376.85
  max_constraint_violation: 2.1493e-06
  feasible: true
  evaluations: 3468
  seconds: 0.57217
  nlopt_status: 3
  settings.step_length: 0.6
  settings.step_height: 0.1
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
  constraint.periodicity: 1.88511e-07
  constraint.eigenvalue: -0.442497
  constraint.phase_velocity: -2.49708
  constraint.torque_q31: -0.825176
  constraint.torque_q32: -0.7343
  constraint.torque_q41: -0.142659
  constraint.torque_q42: -0.943286
  constraint.normal_force: -0.561514
  constraint.friction+: -0.15106
  constraint.friction-: -0.0535138
  constraint.torso: 2.1493e-06
  constraint.clearance: -2.69121e-08
  constraint.corner_current_back: -3.78205
  constraint.corner_target_near: -0.644154
  constraint.clearance_mid: -3.52705
  constraint.swing_descent: -12.4799
  constraint.impact_friction+: -0.602148
  constraint.impact_friction-: -0.392334
  constraint.liftoff: -0.0828348
