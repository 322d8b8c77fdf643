format: rcbf-gait-1
model:
  file: models/rabbit.yaml
  load_mass: 0
  rotor_inertia: false
  femur_length: 0.40000000000000002
  tibia_length: 0.40000000000000002
phase:
  theta_plus: -0.38694480766368133
  theta_minus: 0.33425871538254154
bezier:
  degree: 5
  coefficients:
    q31: [-1.1192772968227871, -1.4834155471641721, -0.71207533588824368, 0.49392801353891735, -0.042330801241567982, -0.098774003878932315]
    q32: [-0.098774003878932315, -0.4274784974507127, -0.6022252152965184, -1.4366629578647079, -1.4615590392155073, -1.1192772968227871]
    q41: [0.61871030680824757, 0.82868924575152492, 0.026005479585364793, 1.4502178144882964e-16, 2.6732359815345719e-18, 0.020110767012983713]
    q42: [0.020110767012983713, 0.13033598135315322, 1.7978332159888779, 1.7765683745907701, 1.2884570465207705, 0.61871030680824757]
properties:
  dtheta_plus: 0.79613654449346227
  step_length: 0.54999999999999993
  step_height: 0.050000000000000003
  step_duration: 1.1776268203306179
  speed: 0.46704099338157717
  max_abs_torque: 53.785001098153998
  min_normal_force_mg: 0.7056968880021135
  max_friction_ratio: 0.44032350791891778
  swing_clearance_mid: 0.17567090174542127
  cost_of_transport: 0.27123189754401572
  torque_cost: 1594.1602709215501
  zero_dynamics_eigenvalue: 0.45358199504147018
  impact_friction_ratio: 0.093520146142935121
  liftoff_velocity: 0.2885621059568993
provenance:
  command: rcbf gait library --clearance-floor 0.06 --descent-rate 0.1 --speed-min 0.3 --friction 0.5 --torso-max 0.6 --reach-r1 0.5 --touchdown-forward 0 --contact-pull-mass 200 --step-first 0.3 --step-spacing 0.05 --step-count 8 --max-seconds 60 --height-min -0.2 --height-max 0.2 --height-spacing 0.05 --out gaits/heights_grid_pull --loads 0,5,10,15,20 (load 0 kg) (step 0.55 m, height 0.05 m, degree 5, started from rabbit_0.55.yaml)
  rcbf_version: 0.1.0
  git: 36f80cc-dirty
  date: 2026-12-22T13:43:35Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 1594.16
  max_constraint_violation: 2.77733e-06
  feasible: true
  evaluations: 3485
  seconds: 0.852361
  nlopt_status: 3
  settings.step_length: 0.55
  settings.step_height: 0.05
  settings.stone_width: 0.05
  settings.corner_clearance: 0.02
  settings.speed: free
  settings.reach_R1: 0.5
  settings.speed_min: 0.3
  settings.contact_pull_mass: 200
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
  constraint.periodicity: -2.77733e-06
  constraint.eigenvalue: -0.446418
  constraint.phase_velocity: -3.03029
  constraint.torque_q31: -0.872083
  constraint.torque_q32: -0.988674
  constraint.torque_q41: -0.965314
  constraint.torque_q42: -0.995214
  constraint.normal_force: -0.505697
  constraint.friction+: -0.0421132
  constraint.friction-: -0.286947
  constraint.torso: -0.0251714
  constraint.contact_pull: 1.91909e-06
  constraint.reach: -0.391093
  constraint.clearance: -1.78339e-09
  constraint.corner_current_back: -2.95938
  constraint.corner_target_near: -1.99854
  constraint.clearance_mid: -2.51342
  constraint.swing_descent: -10.8142
  constraint.touchdown_forward: -2.28748e-09
  constraint.impact_friction+: -0.590942
  constraint.impact_friction-: -0.404714
  constraint.liftoff: -0.238866
  constraint.speed_min: -0.556837
