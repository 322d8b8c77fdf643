format: rcbf-gait-1
model:
  file: models/rabbit.yaml
  load_mass: 20
  load_position: 0.23999999999999999
  rotor_inertia: false
  femur_length: 0.40000000000000002
  tibia_length: 0.40000000000000002
phase:
  theta_plus: -0.438538501946516
  theta_minus: 0.065763964987581497
bezier:
  degree: 5
  coefficients:
    q31: [-1.1684352599909114, -2.066231925780504, -0.18045985665128081, -0.21509718683846019, 0.26668973882162428, -0.34113072835191915]
    q32: [-0.34113072835191915, -1.3830623564789577, 1.4999994286773943, -1.5, -1.5, -1.1684352599909114]
    q41: [0.99838197802331952, 1.2185414725644577, 0, 0, 0, 0.35237784861353005]
    q42: [0.35237784861353005, 0.86633085797709852, 1.8, 1.8, 1.7999999999782168, 0.99838197802331952]
properties:
  dtheta_plus: 0
  step_length: 0.34999999999999987
  step_height: 0.14999999999999999
  step_duration: 504302.46693409566
  speed: 6.9402793551223952e-07
  max_abs_torque: 70.181002859091564
  min_normal_force_mg: 0.64446896152515032
  max_friction_ratio: 0.50328392458980442
  swing_clearance_mid: 0.27322211656509648
  cost_of_transport: 1.258419493031379
  torque_cost: 4757911727.8790741
  zero_dynamics_eigenvalue: 0.53307581632581569
  impact_friction_ratio: 0.15381469270884249
  liftoff_velocity: 0
provenance:
  command: rcbf gait library --clearance-floor 0.06 --descent-rate 0.1 --speed-min 0.3 --friction 0.5 --torso-max 0.6 --reach-r1 0.5 --step-first 0.3 --step-spacing 0.05 --step-count 8 --max-seconds 60 --height-min -0.2 --height-max 0.2 --height-spacing 0.05 --out gaits/heights_grid --loads 0,5,10,15,20 (load 20 kg) (step 0.35 m, height 0.15 m, degree 5, started from rabbit_0.35_+0.10.yaml)
  rcbf_version: 0.1.0
  git: 1323ce1-dirty
  date: 2026-12-22T11:15:17Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 3.08899e+09
  max_constraint_violation: 63.8432
  feasible: false
  evaluations: 1062
  seconds: 0.197418
  nlopt_status: 3
  settings.step_length: 0.35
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
  constraint.periodicity: -1.05006
  constraint.eigenvalue: -0.366924
  constraint.phase_velocity: 63.8432
  constraint.torque_q31: -0.742573
  constraint.torque_q32: -0.856704
  constraint.torque_q41: -0.646735
  constraint.torque_q42: -0.990602
  constraint.normal_force: -0.447139
  constraint.friction+: -0.500952
  constraint.friction-: 0.000148067
  constraint.torso: -0.107966
  constraint.reach: 2.26526e-06
  constraint.clearance: 0.141887
  constraint.corner_current_back: -4.72375
  constraint.corner_target_near: -2.26253
  constraint.clearance_mid: -4.46444
  constraint.swing_descent: -29.4387
  constraint.impact_friction+: -0.342161
  constraint.impact_friction-: -0.646215
  constraint.liftoff: -0.222001
  constraint.speed_min: 0.999997
