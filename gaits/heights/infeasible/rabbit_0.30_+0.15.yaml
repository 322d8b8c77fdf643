format: rcbf-gait-1
model:
  file: models/rabbit.yaml
  load_mass: 0
  rotor_inertia: false
  femur_length: 0.40000000000000002
  tibia_length: 0.40000000000000002
phase:
  theta_plus: -0.26849331499381035
  theta_minus: 0.15539111738737127
bezier:
  degree: 5
  coefficients:
    q31: [-1.4598312025326585, -2.4506646703165247, -0.015561927594035671, -1.3856587460718743, -0.20697195836415838, -0.44461237951303023]
    q32: [-0.44461237951303023, -0.70632113625812187, 1.5, -1.4999999475165104, -1.4607475374864238, -1.4598312025326585]
    q41: [1.1826757812768931, 1.1382853594930327, 0, 0, 1.8, 6.999999999999999e-06]
    q42: [6.999999999999999e-06, -1.5522416305660851, 1.8, 1.5813648503896771, 1.8, 1.1826757812768931]
properties:
  dtheta_plus: 0.3249796961256301
  step_length: 0.30000000000000016
  step_height: 0.14999999999999999
  step_duration: 0.49640884863754825
  speed: 0.6043405568280763
  max_abs_torque: 2150.4205088602275
  min_normal_force_mg: -1.2780787108919949
  max_friction_ratio: 88.053626911094014
  swing_clearance_mid: 0.2924546461829004
  cost_of_transport: 17.049248522613052
  torque_cost: 569646.86810370232
  zero_dynamics_eigenvalue: 0.62296256006266526
  impact_friction_ratio: 0.64250946921737495
  liftoff_velocity: 0.12229824255514057
provenance:
  command: rcbf gait library --clearance-floor 0.06 --descent-rate 0.1 --step-first 0.3 --step-spacing 0.05 --step-count 8 --max-seconds 60 --height-min -0.2 --height-max 0.2 --height-spacing 0.05 --out gaits/heights (step 0.3 m, height 0.15 m, degree 5, started from rabbit_0.30_+0.10.yaml)
  rcbf_version: 0.1.0
  git: 90ac1b8-dirty
  date: 2026-12-22T07:15:45Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 37125.4
  max_constraint_violation: 1.06591
  feasible: false
  evaluations: 1425
  seconds: 0.244558
  nlopt_status: 3
  settings.step_length: 0.3
  settings.step_height: 0.15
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
  constraint.periodicity: 0.282938
  constraint.eigenvalue: -0.277037
  constraint.phase_velocity: 0.894509
  constraint.torque_q31: 1.06591
  constraint.torque_q32: 0.0222025
  constraint.torque_q41: 0.190657
  constraint.torque_q42: -0.859495
  constraint.normal_force: -0.126867
  constraint.friction+: 0.0539628
  constraint.friction-: 0.213092
  constraint.clearance: 0.0343066
  constraint.corner_current_back: -3.17554
  constraint.corner_target_near: -0.686435
  constraint.clearance_mid: -4.84909
  constraint.swing_descent: -34.9026
  constraint.impact_friction+: 0.0357637
  constraint.impact_friction-: -1.04534
  constraint.liftoff: -0.432762
