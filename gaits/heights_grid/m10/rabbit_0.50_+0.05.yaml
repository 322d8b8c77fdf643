format: rcbf-gait-1
model:
  file: models/rabbit.yaml
  load_mass: 10
  load_position: 0.23999999999999999
  rotor_inertia: false
  femur_length: 0.40000000000000002
  tibia_length: 0.40000000000000002
phase:
  theta_plus: -0.35989303770460673
  theta_minus: 0.292694588333827
bezier:
  degree: 5
  coefficients:
    q31: [-1.016801394771496, -1.2057053054625451, -0.51558309810206504, 0.43914206547842166, -0.13518350638719115, -0.095744589752803255]
    q32: [-0.095744589752803255, -0.31069178638192085, -0.28911255190718577, -0.72105820415684285, -1.5, -1.016801394771496]
    q41: [0.59706566985947729, 0.73642128873121449, 4.3523723494149963e-15, 1.134815430334601e-19, 5.7992012215065986e-21, 0.060127311898959257]
    q42: [0.060127311898959257, 0.22309934874780199, 1.7999999999999963, 1.7999999999999929, 1.8, 0.59706566985947729]
properties:
  dtheta_plus: 0.75887925395158962
  step_length: 0.49999999999999989
  step_height: 0.050000000000000003
  step_duration: 1.2703098150036043
  speed: 0.3936047679821959
  max_abs_torque: 54.68256761012244
  min_normal_force_mg: 0.81413598818240929
  max_friction_ratio: 0.42605672454490895
  swing_clearance_mid: 0.22268499235835024
  cost_of_transport: 0.30117555319132788
  torque_cost: 1845.9400979116306
  zero_dynamics_eigenvalue: 0.51402833975137119
  impact_friction_ratio: 0.2905395739605719
  liftoff_velocity: 0.28203331396630421
provenance:
  command: rcbf gait library --clearance-floor 0.06 --descent-rate 0.1 --speed-min 0.3 --friction 0.5 --torso-max 0.6 --reach-r1 0.5 --step-first 0.3 --step-spacing 0.05 --step-count 8 --max-seconds 60 --height-min -0.2 --height-max 0.2 --height-spacing 0.05 --out gaits/heights_grid --loads 0,5,10,15,20 (load 10 kg) (step 0.5 m, height 0.05 m, degree 5, started from rabbit_0.50.yaml)
  rcbf_version: 0.1.0
  git: 1323ce1-dirty
  date: 2026-12-22T11:14:01Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 1845.94
  max_constraint_violation: 2.6812e-06
  feasible: true
  evaluations: 632
  seconds: 0.101312
  nlopt_status: 3
  settings.step_length: 0.5
  settings.step_height: 0.05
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
  constraint.periodicity: -2.6812e-06
  constraint.eigenvalue: -0.385972
  constraint.phase_velocity: -1.27297
  constraint.torque_q31: -0.867214
  constraint.torque_q32: -0.967192
  constraint.torque_q41: -0.917581
  constraint.torque_q42: -0.981917
  constraint.normal_force: -0.614135
  constraint.friction+: -0.0601994
  constraint.friction-: -0.367953
  constraint.torso: -0.259335
  constraint.reach: -0.4
  constraint.clearance: -3.42928e-09
  constraint.corner_current_back: -4.29096
  constraint.corner_target_near: -1.80376e-09
  constraint.clearance_mid: -3.4537
  constraint.swing_descent: -10.3275
  constraint.impact_friction+: -0.759148
  constraint.impact_friction-: -0.201143
  constraint.liftoff: -0.238893
  constraint.speed_min: -0.312045
