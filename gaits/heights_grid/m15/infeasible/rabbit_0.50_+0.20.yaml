format: rcbf-gait-1
model:
  file: models/rabbit.yaml
  load_mass: 15
  load_position: 0.23999999999999999
  rotor_inertia: false
  femur_length: 0.40000000000000002
  tibia_length: 0.40000000000000002
phase:
  theta_plus: -0.59440622876916849
  theta_minus: 0.12507934619715499
bezier:
  degree: 5
  coefficients:
    q31: [-1.3758129178228269, -2.3121427396062324, -0.67987988885155326, 0.39010621992934857, 0.24087042387144952, -0.25117535693738713]
    q32: [-0.25117535693738713, -1.1320573074486007, 1.158183496547891, -1.4999999996063427, -1.4999999998763565, -1.3758129178228269]
    q41: [0.9306595667315638, 1.2440963697159715, 0, 0, 0, 0.12035559489333147]
    q42: [0.12035559489333147, 0.32659459795532403, 1.8, 1.8, 1.8, 0.9306595667315638]
properties:
  dtheta_plus: 0
  step_length: 0.49999999999999978
  step_height: 0.20000000000000001
  step_duration: 719485.57496632147
  speed: 6.9494096531873401e-07
  max_abs_torque: 118.46488925734845
  min_normal_force_mg: 0.5522871638712743
  max_friction_ratio: 0.98428029226177527
  swing_clearance_mid: 0.2100643754889161
  cost_of_transport: 1.3004078730116069
  torque_cost: 7880549131.2880449
  zero_dynamics_eigenvalue: 0.44759137450854297
  impact_friction_ratio: 0.17306090233588844
  liftoff_velocity: 0
provenance:
  command: rcbf gait library --clearance-floor 0.06 --descent-rate 0.1 --speed-min 0.3 --friction 0.5 --torso-max 0.6 --reach-r1 0.5 --step-first 0.35 --step-spacing 0.05 --step-count 7 --max-seconds 60 --height-min -0.2 --height-max 0.2 --height-spacing 0.05 --out gaits/heights_grid/m15 --fallback gaits/heights_grid/m10 (step 0.5 m, height 0.2 m, degree 5, started from rabbit_0.50_+0.10.yaml)
  rcbf_version: 0.1.0
  git: 62c4aaf-dirty
  date: 2026-12-22T10:58:31Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 6.34378e+09
  max_constraint_violation: 161.241
  feasible: false
  evaluations: 878
  seconds: 0.166588
  nlopt_status: "stopped: nlopt roundoff-limited"
  settings.step_length: 0.5
  settings.step_height: 0.2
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
  constraint.periodicity: -1.01139
  constraint.eigenvalue: -0.452409
  constraint.phase_velocity: 161.241
  constraint.torque_q31: -0.389452
  constraint.torque_q32: -0.694026
  constraint.torque_q41: -0.69153
  constraint.torque_q42: -0.980194
  constraint.normal_force: -0.360862
  constraint.friction+: -0.475767
  constraint.friction-: 0.300769
  constraint.torso: 0.109814
  constraint.reach: -0.4
  constraint.clearance: 0.227355
  constraint.corner_current_back: -4.50399
  constraint.corner_target_near: -1.12443
  constraint.clearance_mid: -3.20129
  constraint.swing_descent: -16.5607
  constraint.impact_friction+: -0.663203
  constraint.impact_friction-: -0.32215
  constraint.liftoff: -0.150812
  constraint.speed_min: 0.999997
