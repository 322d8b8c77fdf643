format: rcbf-gait-1
model:
  file: models/rabbit.yaml
  load_mass: 10
  load_position: 0.23999999999999999
  rotor_inertia: false
  femur_length: 0.40000000000000002
  tibia_length: 0.40000000000000002
phase:
  theta_plus: -0.5652029612847812
  theta_minus: -0.083886778644881144
bezier:
  degree: 5
  coefficients:
    q31: [-1.4326270832970103, -2.6951370874031042, -0.86926473034335416, -0.32350887990739075, 0.21849035002084069, -0.63281109799709467]
    q32: [-0.63281109799709467, -2.0698042009707258, 0.14644555428355158, -1.0107369372669937, -1.5, -1.4326270832970103]
    q41: [1.1003682658032659, 1.4093266846977481, 0, 0.65410915579092188, 0, 0.46336866048323494]
    q42: [0.46336866048323494, 1.1489685110400067, 1.8, 1.7999872808850208, 1.8, 1.1003682658032659]
properties:
  dtheta_plus: 0.33766470560636025
  step_length: 0.30000000000000004
  step_height: 0.20000000000000001
  step_duration: 95461.538668022476
  speed: 3.1426269069816855e-06
  max_abs_torque: 1629024389.0546868
  min_normal_force_mg: -6772971.1345049664
  max_friction_ratio: 31.568910891123949
  swing_clearance_mid: 0.19937640311817453
  cost_of_transport: 144196.44449828495
  torque_cost: 50423839079762.281
  zero_dynamics_eigenvalue: 31885.745995241356
  impact_friction_ratio: 0.05692476435277119
  liftoff_velocity: 0.12683586546974066
provenance:
  command: rcbf gait library --clearance-floor 0.06 --descent-rate 0.1 --friction 0.5 --step-first 0.3 --step-spacing 0.05 --step-count 8 --max-seconds 60 --height-min -0.2 --height-max 0.2 --height-spacing 0.05 --out /tmp/heights_m10f (step 0.3 m, height 0.2 m, degree 5, started from rabbit_0.30_+0.10.yaml)
  rcbf_version: 0.1.0
  git: 1920049-dirty
  date: 2026-12-22T08:05:20Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 6.8897e+18
  max_constraint_violation: 3.63094e+10
  feasible: false
  evaluations: 773
  seconds: 0.28594
  nlopt_status: 3
  settings.step_length: 0.3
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
  constraint.periodicity: -58838.9
  constraint.eigenvalue: 31884.8
  constraint.phase_velocity: 3.63094e+10
  constraint.torque_q31: 1.62101e+10
  constraint.torque_q32: 5.44332e+09
  constraint.torque_q41: 2.75324e+09
  constraint.torque_q42: 1.80712e+08
  constraint.normal_force: 165733
  constraint.friction+: 72374.8
  constraint.friction-: 93358.1
  constraint.clearance: 0.253704
  constraint.corner_current_back: -4.70334
  constraint.corner_target_near: -1.69519
  constraint.clearance_mid: -2.98753
  constraint.swing_descent: -32.0346
  constraint.impact_friction+: -0.442359
  constraint.impact_friction-: -0.556025
  constraint.liftoff: -0.240404
