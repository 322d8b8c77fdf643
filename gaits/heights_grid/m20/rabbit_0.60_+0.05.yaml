format: rcbf-gait-1
model:
  file: models/rabbit.yaml
  load_mass: 20
  load_position: 0.23999999999999999
  rotor_inertia: false
  femur_length: 0.40000000000000002
  tibia_length: 0.40000000000000002
phase:
  theta_plus: -0.47017976501039926
  theta_minus: 0.30754576620725893
bezier:
  degree: 5
  coefficients:
    q31: [-1.0864704704540551, -1.0534146725413323, -0.43665577820072626, -0.30957741536526895, -0.87823753349627987, -0.29657933333445557]
    q32: [-0.29657933333445557, 0.22685192069998078, 0.013615389513332353, -1.2972659677020821, -1.5, -1.0864704704540551]
    q41: [0.25669084538008224, 0.6488133736737749, 0, 3.0738963298712488e-16, 0.70805632119993034, 0.23235963357619951]
    q42: [0.23235963357619951, -0.40529782133599757, 1.8, 1.0801055899389456, 0.43880560220073622, 0.25669084538008224]
properties:
  dtheta_plus: 1.5616909062087263
  step_length: 0.59999999999999987
  step_height: 0.050000000000000003
  step_duration: 0.94379076451404076
  speed: 0.63573412938506635
  max_abs_torque: 149.99273321517794
  min_normal_force_mg: 1.2960238367417682
  max_friction_ratio: 0.46067614108170946
  swing_clearance_mid: 0.089793026958448097
  cost_of_transport: 0.427897171181507
  torque_cost: 3253.984921372004
  zero_dynamics_eigenvalue: 0.79612284681596979
  impact_friction_ratio: 0.38501403038978232
  liftoff_velocity: 0.41519707229832081
provenance:
  command: rcbf gait library --clearance-floor 0.06 --descent-rate 0.1 --speed-min 0.3 --friction 0.5 --torso-max 0.6 --reach-r1 0.5 --step-first 0.35 --step-spacing 0.05 --step-count 7 --max-seconds 60 --height-min -0.2 --height-max 0.2 --height-spacing 0.05 --out gaits/heights_grid/m20 --fallback gaits/heights_grid/m15 (step 0.6 m, height 0.05 m, degree 5, started from rabbit_0.60.yaml)
  rcbf_version: 0.1.0
  git: 62c4aaf-dirty
  date: 2026-12-22T10:59:12Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 3253.97
  max_constraint_violation: 3.96617e-06
  feasible: true
  evaluations: 680
  seconds: 0.111395
  nlopt_status: 3
  settings.step_length: 0.6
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
  constraint.periodicity: -3.96617e-06
  constraint.eigenvalue: -0.103877
  constraint.phase_velocity: -4.88622
  constraint.torque_q31: -7.26288e-05
  constraint.torque_q32: -0.714473
  constraint.torque_q41: -0.93376
  constraint.torque_q42: -0.894511
  constraint.normal_force: -1.09894
  constraint.friction+: -0.132162
  constraint.friction-: -0.0566286
  constraint.torso: -0.108413
  constraint.reach: -0.4
  constraint.clearance: -4.77066e-07
  constraint.corner_current_back: -1.10742
  constraint.corner_target_near: -7.16436e-06
  constraint.clearance_mid: -0.795861
  constraint.swing_descent: -3.68978
  constraint.impact_friction+: -0.825914
  constraint.impact_friction-: -0.107307
  constraint.liftoff: -0.185875
  constraint.speed_min: -1.11919
