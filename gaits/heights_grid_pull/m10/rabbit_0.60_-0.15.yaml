format: rcbf-gait-1
model:
  file: models/rabbit.yaml
  load_mass: 10
  load_position: 0.23999999999999999
  rotor_inertia: false
  femur_length: 0.40000000000000002
  tibia_length: 0.40000000000000002
phase:
  theta_plus: -0.28381170881053497
  theta_minus: 0.54657125329426903
bezier:
  degree: 5
  coefficients:
    q31: [-0.12541264185071505, -0.30603616624585506, 0.042805780979003241, 0.551457841379556, 0.27625670670487251, 0.26523329876043028]
    q32: [0.26523329876043028, -0.02448139953720363, -0.49898821229798229, -0.621590413672375, -0.128466832858112, -0.12541264185071505]
    q41: [0.0029735110179070841, -0.087316274671750363, 3.0110216035921541e-16, 0.3135762948364168, 0.75757039178470131, 0.88244755400522445]
    q42: [0.88244755400522445, 0.91773359767021012, 1.6865752980025877, 1.6401790819063817, 3.6702550512275511e-15, 0.0029735110179070841]
properties:
  dtheta_plus: 0.72502911799180936
  step_length: 0.60000000000000009
  step_height: -0.14999999999999999
  step_duration: 1.5236619293245821
  speed: 0.39378814187867228
  max_abs_torque: 77.089564737970491
  min_normal_force_mg: 1.0102305262024838
  max_friction_ratio: 0.49999870581815237
  swing_clearance_mid: 0.1314507043083698
  cost_of_transport: 0.28900488820073605
  torque_cost: 2985.2887373989029
  zero_dynamics_eigenvalue: 0.46947690914739554
  impact_friction_ratio: 0.27149007147225751
  liftoff_velocity: 0.38171970418587053
provenance:
  command: rcbf gait library --clearance-floor 0.06 --descent-rate 0.1 --speed-min 0.3 --friction 0.5 --torso-max 0.6 --reach-r1 0.5 --touchdown-forward 0 --contact-pull-mass 200 --step-first 0.3 --step-spacing 0.05 --step-count 8 --max-seconds 60 --height-min -0.2 --height-max 0.2 --height-spacing 0.05 --out gaits/heights_grid_pull --loads 0,5,10,15,20 (load 10 kg) (step 0.6 m, height -0.15 m, degree 5, started from rabbit_0.60_-0.10.yaml)
  rcbf_version: 0.1.0
  git: 36f80cc-dirty
  date: 2026-12-22T13:41:29Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 2985.29
  max_constraint_violation: 5.55585e-06
  feasible: true
  evaluations: 4445
  seconds: 1.08401
  nlopt_status: 3
  settings.step_length: 0.6
  settings.step_height: -0.15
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
  constraint.periodicity: -9.87163e-07
  constraint.eigenvalue: -0.430523
  constraint.phase_velocity: -0.185727
  constraint.torque_q31: -0.86743
  constraint.torque_q32: -0.988532
  constraint.torque_q41: -0.737978
  constraint.torque_q42: -0.985118
  constraint.normal_force: -0.810966
  constraint.friction+: -1.39381e-06
  constraint.friction-: -0.412391
  constraint.torso: -0.544583
  constraint.contact_pull: 5.55585e-06
  constraint.reach: -0.4
  constraint.clearance: -1.92467e-10
  constraint.corner_previous_front: -3.21513e-07
  constraint.corner_current_front: -2.41947
  constraint.clearance_mid: -1.62901
  constraint.swing_descent: -5.46493
  constraint.touchdown_forward: -6.42072e-09
  constraint.impact_friction+: -0.744539
  constraint.impact_friction-: -0.220527
  constraint.liftoff: -0.217255
  constraint.speed_min: -0.312647
