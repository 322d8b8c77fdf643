format: rcbf-gait-1
model:
  file: models/rabbit.yaml
  load_mass: 20
  load_position: 0.23999999999999999
  rotor_inertia: false
  femur_length: 0.40000000000000002
  tibia_length: 0.40000000000000002
phase:
  theta_plus: -0.54022300892737818
  theta_minus: 0.29326332116456205
bezier:
  degree: 5
  coefficients:
    q31: [-1.4246090859405971, -2.0612108939525982, -0.48089550943217041, 0.080836442596138439, -0.24946708716074417, -0.17432644999213909]
    q32: [-0.17432644999213909, -0.23278060097354625, 1.4999999995239905, -1.4999999999328772, -1.4999999991043305, -1.4246090859405971]
    q41: [0.91727207424435964, 1.4308057051842831, 0, 0, 0.53976042453724582, 0.08367946253132405]
    q42: [0.08367946253132405, -0.51778230097852596, 1.7999999999949774, 1.8, 1.7857524985637379, 0.91727207424435964]
properties:
  dtheta_plus: 0.32716042409062185
  step_length: 0.59999999999999998
  step_height: 0.14999999999999999
  step_duration: 775142.53358292056
  speed: 7.7405118930403167e-07
  max_abs_torque: 76.061216744455152
  min_normal_force_mg: 1.1575354413938534
  max_friction_ratio: 0.3627041449705693
  swing_clearance_mid: 0.26775681490494008
  cost_of_transport: 0.5641262889630102
  torque_cost: 2992170978.0209227
  zero_dynamics_eigenvalue: 0.43976151996749308
  impact_friction_ratio: 0.4661429589643592
  liftoff_velocity: 0.033688434566871837
provenance:
  command: rcbf gait library --clearance-floor 0.06 --descent-rate 0.1 --speed-min 0.3 --friction 0.5 --torso-max 0.6 --reach-r1 0.5 --step-first 0.3 --step-spacing 0.05 --step-count 8 --max-seconds 60 --height-min -0.2 --height-max 0.2 --height-spacing 0.05 --out gaits/heights_grid --loads 0,5,10,15,20 (load 20 kg) (step 0.6 m, height 0.15 m, degree 5, started from rabbit_0.60_+0.10.yaml)
  rcbf_version: 0.1.0
  git: 1323ce1-dirty
  date: 2026-12-22T11:15:28Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 6.64282e+08
  max_constraint_violation: 9.62156
  feasible: false
  evaluations: 915
  seconds: 0.173665
  nlopt_status: 3
  settings.step_length: 0.6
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
  constraint.periodicity: -0.477765
  constraint.eigenvalue: -0.460238
  constraint.phase_velocity: 9.62156
  constraint.torque_q31: -0.338129
  constraint.torque_q32: -0.659609
  constraint.torque_q41: -0.218496
  constraint.torque_q42: -0.937288
  constraint.normal_force: -0.905454
  constraint.friction+: -0.272031
  constraint.friction-: 0.00112991
  constraint.torso: 0.00622743
  constraint.reach: -0.4
  constraint.clearance: 0.10288
  constraint.corner_current_back: -4.18222
  constraint.corner_target_near: 0.0732768
  constraint.clearance_mid: -4.35514
  constraint.swing_descent: -7.91603
  constraint.impact_friction+: -0.875678
  constraint.impact_friction-: -0.0306868
  constraint.liftoff: -0.0735008
  constraint.speed_min: 0.999993
