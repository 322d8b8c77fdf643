format: rcbf-gait-1
model:
  file: models/rabbit.yaml
  load_mass: 20
  load_position: 0.23999999999999999
  rotor_inertia: false
  femur_length: 0.40000000000000002
  tibia_length: 0.40000000000000002
phase:
  theta_plus: -0.4607308157922762
  theta_minus: 0.39583711827701235
bezier:
  degree: 5
  coefficients:
    q31: [-1.1819460296410467, -1.9024220714730977, -0.51069455254615592, 0.58754280169390194, -0.082578850152071878, -0.051782322897451383]
    q32: [-0.051782322897451383, -0.41959446010615764, 0.66226673592061769, -1.1452534813821207, -1.5, -1.1819460296410467]
    q41: [0.56570416019487091, 1.3597882887352559, 1.8634724839594607e-20, 0, 5.4621766636640812e-17, 0.018512614846257488]
    q42: [0.018512614846257488, 0.16290223114916716, 0.9025275858926487, 1.5778567224450666, 1.0299157706774273, 0.56570416019487091]
properties:
  dtheta_plus: 0.75494515752981028
  step_length: 0.65000000000000013
  step_height: 0.050000000000000003
  step_duration: 1.4659589956994237
  speed: 0.44339575793515196
  max_abs_torque: 95.864208036116906
  min_normal_force_mg: 0.99105345153117907
  max_friction_ratio: 0.49999727816917133
  swing_clearance_mid: 0.099423036438559931
  cost_of_transport: 0.50130515413214649
  torque_cost: 5141.5762625262405
  zero_dynamics_eigenvalue: 0.4237362030488725
  impact_friction_ratio: 0.18097592448179747
  liftoff_velocity: 0.18077050441417658
provenance:
  command: rcbf gait library --clearance-floor 0.06 --descent-rate 0.1 --speed-min 0.3 --friction 0.5 --torso-max 0.6 --reach-r1 0.5 --touchdown-forward 0 --contact-pull-mass 200 --step-first 0.3 --step-spacing 0.05 --step-count 8 --max-seconds 60 --height-min -0.2 --height-max 0.2 --height-spacing 0.05 --out gaits/heights_grid_pull --loads 0,5,10,15,20 (load 20 kg) (step 0.65 m, height 0.05 m, degree 5, started from rabbit_0.65.yaml)
  rcbf_version: 0.1.0
  git: 36f80cc-dirty
  date: 2026-12-22T13:44:21Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 5141.55
  max_constraint_violation: 3.9345e-06
  feasible: true
  evaluations: 3264
  seconds: 0.517424
  nlopt_status: 3
  settings.step_length: 0.65
  settings.step_height: 0.05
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
  constraint.periodicity: -3.82491e-06
  constraint.eigenvalue: -0.476264
  constraint.phase_velocity: -1.07879
  constraint.torque_q31: -0.59768
  constraint.torque_q32: -0.951353
  constraint.torque_q41: -0.860315
  constraint.torque_q42: -0.993733
  constraint.normal_force: -0.791052
  constraint.friction+: -2.27318e-06
  constraint.friction-: -0.268421
  constraint.torso: 1.62888e-06
  constraint.contact_pull: 3.9345e-06
  constraint.reach: -0.4
  constraint.clearance: -3.0716e-07
  constraint.corner_current_back: -1.66086
  constraint.corner_target_near: -1.24825
  constraint.clearance_mid: -0.988461
  constraint.swing_descent: -9.12836
  constraint.touchdown_forward: -4.02808e-05
  constraint.impact_friction+: -0.670091
  constraint.impact_friction-: -0.313925
  constraint.liftoff: -0.128679
  constraint.speed_min: -0.478053
