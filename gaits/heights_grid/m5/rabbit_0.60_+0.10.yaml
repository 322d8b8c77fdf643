format: rcbf-gait-1
model:
  file: models/rabbit.yaml
  load_mass: 5
  load_position: 0.23999999999999999
  rotor_inertia: false
  femur_length: 0.40000000000000002
  tibia_length: 0.40000000000000002
phase:
  theta_plus: -0.41963466946648498
  theta_minus: 0.40821358964891219
bezier:
  degree: 5
  coefficients:
    q31: [-1.2712856783089186, -2.095601317183021, -0.34859343531036685, 0.2858213595524407, 0.39478290131957888, 0.036530930711550613]
    q32: [0.036530930711550613, -0.59543963830224045, 1.2126750455636985, -1.5, -1.2852356319007727, -1.2712856783089186]
    q41: [1.0420586916816101, 1.5304915246970543, 0, 3.6974973381120337e-22, 0, 0.082121991871466224]
    q42: [0.082121991871466224, 0.23306300983566686, 1.8, 1.7203081110700844, 1.8, 1.0420586916816101]
properties:
  dtheta_plus: 0.6944684186212523
  step_length: 0.59999999999999998
  step_height: 0.10000000000000001
  step_duration: 1.3505906157610847
  speed: 0.44425008807120137
  max_abs_torque: 100.69941699268756
  min_normal_force_mg: 0.81669473414763005
  max_friction_ratio: 0.40033485428085952
  swing_clearance_mid: 0.26350375673299153
  cost_of_transport: 0.55896716839755278
  torque_cost: 5333.3855743931244
  zero_dynamics_eigenvalue: 0.40875905211823427
  impact_friction_ratio: 0.10392313445670739
  liftoff_velocity: 0.085109057887833989
provenance:
  command: rcbf gait library --clearance-floor 0.06 --descent-rate 0.1 --speed-min 0.3 --friction 0.5 --torso-max 0.6 --step-first 0.3 --step-spacing 0.05 --step-count 8 --max-seconds 60 --height-min -0.2 --height-max 0.2 --height-spacing 0.05 --out gaits/heights_grid/m5 (step 0.6 m, height 0.1 m, degree 5, started from rabbit_0.60_+0.05.yaml)
  rcbf_version: 0.1.0
  git: 5f7d850-dirty
  date: 2026-12-22T10:32:36Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 5333.39
  max_constraint_violation: 2.3324e-06
  feasible: true
  evaluations: 3944
  seconds: 0.969071
  nlopt_status: 3
  settings.step_length: 0.6
  settings.step_height: 0.1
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
  constraint.periodicity: 1.62209e-07
  constraint.eigenvalue: -0.491241
  constraint.phase_velocity: -1.55265
  constraint.torque_q31: -0.809488
  constraint.torque_q32: -0.842293
  constraint.torque_q41: -0.554745
  constraint.torque_q42: -0.977355
  constraint.normal_force: -0.616695
  constraint.friction+: -0.182983
  constraint.friction-: -0.154896
  constraint.torso: 2.3324e-06
  constraint.clearance: -2.2555e-08
  constraint.corner_current_back: -4.34204
  constraint.corner_target_near: -0.580187
  constraint.clearance_mid: -4.27008
  constraint.swing_descent: -12.5821
  constraint.impact_friction+: -0.600688
  constraint.impact_friction-: -0.393955
  constraint.liftoff: -0.086731
  constraint.speed_min: -0.480831
