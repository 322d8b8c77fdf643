format: rcbf-gait-1
model:
  file: models/rabbit.yaml
  load_mass: 5
  load_position: 0.23999999999999999
  rotor_inertia: false
  femur_length: 0.40000000000000002
  tibia_length: 0.40000000000000002
phase:
  theta_plus: -0.40106016678439615
  theta_minus: 0.049175300268556432
bezier:
  degree: 5
  coefficients:
    q31: [-1.1057137480007102, -1.960980078384752, -0.17615987071345465, -0.0028312867025349921, 0.2106846460001186, -0.35926879916423565]
    q32: [-0.35926879916423565, -1.4142264504035194, 0.037921105311471484, -0.94158936245578617, -1.4999999999530271, -1.1057137480007102]
    q41: [1.1488808399896182, 1.5989415792498967, 6.0418063781153553e-11, 1.2296071712908363e-11, 1.3034193263266539e-10, 0.55646187642257416]
    q42: [0.55646187642257416, 1.4683768209238468, 1.8, 1.8, 1.8, 1.1488808399896182]
properties:
  dtheta_plus: 0
  step_length: 0.3000000000000001
  step_height: 0.14999999999999999
  step_duration: 450235.4670529514
  speed: 6.6631800902685802e-07
  max_abs_torque: 63.519346078038581
  min_normal_force_mg: 0.14170789643525067
  max_friction_ratio: 1.1559722300341355
  swing_clearance_mid: 0.25046200869976054
  cost_of_transport: 1.0859983122722772
  torque_cost: 2882781659.6902843
  zero_dynamics_eigenvalue: 0.42246416065117248
  impact_friction_ratio: 0.25252536462545888
  liftoff_velocity: 0
provenance:
  command: rcbf gait library --clearance-floor 0.06 --descent-rate 0.1 --speed-min 0.3 --friction 0.5 --torso-max 0.6 --reach-r1 0.5 --step-first 0.3 --step-spacing 0.05 --step-count 8 --max-seconds 60 --height-min -0.2 --height-max 0.2 --height-spacing 0.05 --out gaits/heights_grid --loads 0,5,10,15,20 (load 5 kg) (step 0.3 m, height 0.15 m, degree 5, started from rabbit_0.30_+0.10.yaml)
  rcbf_version: 0.1.0
  git: 1323ce1-dirty
  date: 2026-12-22T11:14:13Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 2.19075e+09
  max_constraint_violation: 96.2307
  feasible: false
  evaluations: 1042
  seconds: 0.202483
  nlopt_status: 3
  settings.step_length: 0.3
  settings.step_height: 0.15
  settings.stone_width: 0.05
  settings.corner_clearance: 0.02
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
  constraint.periodicity: -1.11609
  constraint.eigenvalue: -0.477536
  constraint.phase_velocity: 96.2307
  constraint.torque_q31: -0.82068
  constraint.torque_q32: -0.947578
  constraint.torque_q41: -0.744878
  constraint.torque_q42: -0.99498
  constraint.normal_force: 0.0408977
  constraint.friction+: -0.198607
  constraint.friction-: 0.103813
  constraint.torso: -0.363287
  constraint.reach: 3.95382e-05
  constraint.clearance: 0.10823
  constraint.corner_current_back: -5.02249
  constraint.corner_target_near: -2.25463
  constraint.clearance_mid: -4.00924
  constraint.swing_descent: -33.7449
  constraint.impact_friction+: -0.239942
  constraint.impact_friction-: -0.729621
  constraint.liftoff: -0.241592
  constraint.speed_min: 0.999998
