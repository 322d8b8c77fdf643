format: rcbf-gait-1
model:
  file: models/rabbit.yaml
  load_mass: 20
  load_position: 0.23999999999999999
  rotor_inertia: false
  femur_length: 0.40000000000000002
  tibia_length: 0.40000000000000002
phase:
  theta_plus: -0.16390294404093397
  theta_minus: 0.35067899361753435
bezier:
  degree: 5
  coefficients:
    q31: [-0.18386739056336007, 0.04563987363757771, 0.081623526180339273, 0.024934719789403374, 0.18807185765222853, 0.20621652320263142]
    q32: [0.20621652320263142, 0.090065469113287902, -0.33931309691801259, -0.93429642644013, -0.5322570996691689, -0.18386739056336007]
    q41: [0.13556276632989464, -0.072833489068283574, 0, 0, 0.097851021582712236, 0.38455881411484827]
    q42: [0.38455881411484827, 0.82805217851256185, 1.8, 1.8, 1.0138291622030331, 0.13556276632989464]
properties:
  dtheta_plus: 0.97854938548771342
  step_length: 0.40000000000000002
  step_height: -0.050000000000000003
  step_duration: 0.61552711600373822
  speed: 0.64984951856705975
  max_abs_torque: 14.801163391042239
  min_normal_force_mg: 0.20000028694542488
  max_friction_ratio: 0.50004307394357339
  swing_clearance_mid: 0.21260352823675749
  cost_of_transport: 0.15702217057203158
  torque_cost: 75.226451997016852
  zero_dynamics_eigenvalue: 0.48493739400498853
  impact_friction_ratio: 0.24754478026885082
  liftoff_velocity: 0.69652897517801537
provenance:
  command: rcbf gait library --clearance-floor 0.06 --descent-rate 0.1 --speed-min 0.3 --friction 0.5 --torso-max 0.6 --step-first 0.35 --step-spacing 0.05 --step-count 7 --max-seconds 60 --height-min -0.2 --height-max 0.2 --height-spacing 0.05 --out gaits/heights_grid/m20 (step 0.4 m, height -0.05 m, degree 5, started from rabbit_0.40.yaml)
  rcbf_version: 0.1.0
  git: 5f7d850-dirty
  date: 2026-12-22T10:33:45Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 75.2265
  max_constraint_violation: 8.53954e-06
  feasible: true
  evaluations: 4675
  seconds: 0.780887
  nlopt_status: 3
  settings.step_length: 0.4
  settings.step_height: -0.05
  settings.stone_width: 0.05
  settings.corner_clearance: 0.02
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
  constraint.periodicity: 3.99704e-07
  constraint.eigenvalue: -0.415063
  constraint.phase_velocity: -8.17659
  constraint.torque_q31: -0.998801
  constraint.torque_q32: -0.990263
  constraint.torque_q41: -0.998934
  constraint.torque_q42: -0.992367
  constraint.normal_force: -6.8281e-07
  constraint.friction+: 8.53954e-06
  constraint.friction-: -0.200009
  constraint.torso: -0.911515
  constraint.clearance: 7.20748e-07
  constraint.corner_previous_front: -0.485742
  constraint.corner_current_front: -3.10545
  constraint.clearance_mid: -3.25207
  constraint.swing_descent: -4.08881
  constraint.impact_friction+: -0.725642
  constraint.impact_friction-: -0.245058
  constraint.liftoff: -0.414803
  constraint.speed_min: -1.16616
