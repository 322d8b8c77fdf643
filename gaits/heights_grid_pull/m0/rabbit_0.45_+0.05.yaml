format: rcbf-gait-1
model:
  file: models/rabbit.yaml
  load_mass: 0
  rotor_inertia: false
  femur_length: 0.40000000000000002
  tibia_length: 0.40000000000000002
phase:
  theta_plus: -0.32645548241961309
  theta_minus: 0.25952440546138322
bezier:
  degree: 5
  coefficients:
    q31: [-0.91515394126304761, -0.99376774692615655, -0.79017438549063801, 0.8345629959133174, -0.040752212507224668, -0.050590525584066265]
    q32: [-0.050590525584066265, -0.26159831457355087, -0.90112320207826868, -1.0359754984275491, -1.4446748655945287, -0.91515394126304761]
    q41: [0.60841329160515789, 0.52819073341108314, 1.4725120576626268e-22, 0, 1.9468304766534065e-21, 0.05124623600918795]
    q42: [0.05124623600918795, 0.18232426111185585, 1.7999999999999521, 1.7999999999996528, 1.5228484368943009, 0.60841329160515789]
properties:
  dtheta_plus: 0.7548969164359437
  step_length: 0.45000000000000007
  step_height: 0.050000000000000003
  step_duration: 1.2191905484641639
  speed: 0.36909734952167494
  max_abs_torque: 40.328178614414497
  min_normal_force_mg: 0.58718659816437324
  max_friction_ratio: 0.47639190743136062
  swing_clearance_mid: 0.19296907646008249
  cost_of_transport: 0.26409277815905707
  torque_cost: 1241.1745022575581
  zero_dynamics_eigenvalue: 0.51378339112117477
  impact_friction_ratio: 0.049027215781209152
  liftoff_velocity: 0.37135567888604692
provenance:
  command: rcbf gait library --clearance-floor 0.06 --descent-rate 0.1 --speed-min 0.3 --friction 0.5 --torso-max 0.6 --reach-r1 0.5 --touchdown-forward 0 --contact-pull-mass 200 --step-first 0.3 --step-spacing 0.05 --step-count 8 --max-seconds 60 --height-min -0.2 --height-max 0.2 --height-spacing 0.05 --out gaits/heights_grid_pull --loads 0,5,10,15,20 (load 0 kg) (step 0.45 m, height 0.05 m, degree 5, started from rabbit_0.45.yaml)
  rcbf_version: 0.1.0
  git: 36f80cc-dirty
  date: 2026-12-22T13:43:29Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 1241.17
  max_constraint_violation: 2.5951e-06
  feasible: true
  evaluations: 995
  seconds: 0.240982
  nlopt_status: 3
  settings.step_length: 0.45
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
  constraint.periodicity: -2.5951e-06
  constraint.eigenvalue: -0.386217
  constraint.phase_velocity: -2.05079
  constraint.torque_q31: -0.927823
  constraint.torque_q32: -0.947194
  constraint.torque_q41: -0.964929
  constraint.torque_q42: -0.994702
  constraint.normal_force: -0.387186
  constraint.friction+: -0.0138617
  constraint.friction-: -0.277295
  constraint.torso: -0.317795
  constraint.contact_pull: 2.55125e-06
  constraint.reach: -0.369555
  constraint.clearance: -7.2805e-09
  constraint.corner_current_back: -3.06671
  constraint.corner_target_near: -2.48847
  constraint.clearance_mid: -2.85938
  constraint.swing_descent: -13.5787
  constraint.touchdown_forward: 1.51075e-08
  constraint.impact_friction+: -0.548369
  constraint.impact_friction-: -0.450432
  constraint.liftoff: -0.347622
  constraint.speed_min: -0.230362
