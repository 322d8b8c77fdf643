format: rcbf-gait-1
model:
  file: models/rabbit.yaml
  load_mass: 20
  load_position: 0.23999999999999999
  rotor_inertia: false
  femur_length: 0.40000000000000002
  tibia_length: 0.40000000000000002
phase:
  theta_plus: -0.55858353067409539
  theta_minus: 0.31791218280193112
bezier:
  degree: 5
  coefficients:
    q31: [-1.5743211780422985, -2.3163510868429973, -0.26308000558989275, -0.33650806086487689, -0.49719656503803977, -0.097825464566272169]
    q32: [-0.097825464566272169, 0.35556672797733252, 1.1007138229574145, -1.5, -1.5, -1.5743211780422985]
    q41: [1.2, 1.7478556766534417, 4.0937251654244956e-13, 1.0568650283023167e-12, 1.3258113761061128, 0]
    q42: [0, -1.7675790922710064, 1.8, 1.7999999999999388, 1.722809168233258, 1.2]
properties:
  dtheta_plus: 0.42594841854189897
  step_length: 0.59999999999999998
  step_height: 0.20000000000000001
  step_duration: 761090.80755461904
  speed: 7.8834219786177291e-07
  max_abs_torque: 99.057005468723588
  min_normal_force_mg: 0.80075616712111397
  max_friction_ratio: 0.34640784087457566
  swing_clearance_mid: 0.1868206462500234
  cost_of_transport: 0.79761929736804826
  torque_cost: 4238657202.7998514
  zero_dynamics_eigenvalue: 0.38056996716378538
  impact_friction_ratio: 0.24775396168013686
  liftoff_velocity: 0.023516865927086045
provenance:
  command: rcbf gait library --clearance-floor 0.06 --descent-rate 0.1 --speed-min 0.3 --friction 0.5 --torso-max 0.6 --reach-r1 0.5 --step-first 0.35 --step-spacing 0.05 --step-count 7 --max-seconds 60 --height-min -0.2 --height-max 0.2 --height-spacing 0.05 --out gaits/heights_grid/m20 --fallback gaits/heights_grid/m15 (step 0.6 m, height 0.2 m, degree 5, started from rabbit_0.60_+0.15.yaml)
  rcbf_version: 0.1.0
  git: 62c4aaf-dirty
  date: 2026-12-22T10:59:13Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 2.03966e+09
  max_constraint_violation: 18.007
  feasible: false
  evaluations: 1221
  seconds: 0.224715
  nlopt_status: 3
  settings.step_length: 0.6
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
  constraint.periodicity: -0.41916
  constraint.eigenvalue: -0.51943
  constraint.phase_velocity: 18.007
  constraint.torque_q31: -0.387286
  constraint.torque_q32: -0.927494
  constraint.torque_q41: 0.00231428
  constraint.torque_q42: -0.977741
  constraint.normal_force: -0.100801
  constraint.friction+: -0.30088
  constraint.friction-: 7.85558e-05
  constraint.torso: 0.0213982
  constraint.reach: -0.4
  constraint.clearance: 0.100115
  constraint.corner_current_back: -3.4868
  constraint.corner_target_near: 2.02761e-05
  constraint.clearance_mid: -2.73641
  constraint.swing_descent: -9.27102
  constraint.impact_friction+: -0.72581
  constraint.impact_friction-: -0.244843
  constraint.liftoff: -0.0408938
  constraint.speed_min: 0.999995
